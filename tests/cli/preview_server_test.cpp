// The preview's HTTP server and site (io/http_server.h, io/preview_site.h) over real
// sockets, and kinema-cli preview's errors. The page itself is tested in chromium
// (tests/conformance/preview_browser.mjs).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "io/document_file.h"
#include "io/http_server.h"
#include "io/preview_site.h"
#include "tests/cli/cli_run.h"

namespace kinema {
namespace {

namespace fs = std::filesystem;

int connectTo(std::uint16_t port)
{
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(port);
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    return fd;
}

// Sends `request` as is and reads until the server closes the connection.
std::string roundTrip(std::uint16_t port, const std::string& request)
{
    const int fd = connectTo(port);
    EXPECT_EQ(::send(fd, request.data(), request.size(), MSG_NOSIGNAL), static_cast<ssize_t>(request.size()));
    std::string answer;
    char buffer[65536];
    for (ssize_t n; (n = ::recv(fd, buffer, sizeof buffer, 0)) > 0;) answer.append(buffer, static_cast<std::size_t>(n));
    ::close(fd);
    return answer;
}

std::string get(std::uint16_t port, const std::string& path) { return roundTrip(port, "GET " + path + " HTTP/1.1\r\nHost: x\r\n\r\n"); }

int status(const std::string& answer) { return answer.size() > 12 ? std::stoi(answer.substr(9, 3)) : -1; }

std::string body(const std::string& answer) { return answer.substr(answer.find("\r\n\r\n") + 4); }

// A server answering with the path it was asked for, on a thread of its own.
struct EchoServer {
    HttpServer server{0, [](const std::string& path) { return HttpResponse{200, "text/plain", "path " + path}; }};
    std::thread thread{[this] { server.run(); }};
    ~EchoServer()
    {
        server.stop();
        thread.join();
    }
};

TEST(HttpServer, AnswersGetWithTheDecodedPathAndRefusesWhatItDoesNotServe)
{
    EchoServer s;
    const std::string ok = get(s.server.port(), "/three/build/a%20b.js?x=1#y");
    EXPECT_EQ(status(ok), 200) << ok;
    EXPECT_EQ(body(ok), "path /three/build/a b.js");
    EXPECT_NE(ok.find("Content-Length: 24\r\n"), std::string::npos) << ok;
    // HEAD: the headers of GET and no body.
    const std::string head = roundTrip(s.server.port(), "HEAD /x HTTP/1.1\r\n\r\n");
    EXPECT_EQ(status(head), 200);
    EXPECT_EQ(body(head), "");
    for (const char* path : {"/three/../package.json", "/three/%2e%2e/package.json", "/./x", "/a/..", "relative", "/a%00b", "/a%5cb", "/%zz"})
        EXPECT_EQ(status(get(s.server.port(), path)), 400) << path;
    EXPECT_EQ(status(roundTrip(s.server.port(), "POST / HTTP/1.1\r\nContent-Length: 0\r\n\r\n")), 405);
    EXPECT_EQ(status(roundTrip(s.server.port(), "GET / HTTP/2.0\r\n\r\n")), 505);
    EXPECT_EQ(status(roundTrip(s.server.port(), "garbage\r\n\r\n")), 400);
    EXPECT_EQ(status(roundTrip(s.server.port(), "GET /" + std::string(20000, 'a'))), 431);
}

TEST(HttpServer, IdleConnectionsDoNotHoldUpOthers)
{
    EchoServer s;
    // A browser keeps preconnected sockets open without a request: 20 of them, then 200
    // requests, each answered while the idle ones stay open.
    std::vector<int> idle;
    for (int i = 0; i < 20; ++i) idle.push_back(connectTo(s.server.port()));
    for (int i = 0; i < 200; ++i) ASSERT_EQ(body(get(s.server.port(), "/n" + std::to_string(i))), "path /n" + std::to_string(i));
    for (int fd : idle) ::close(fd);
    EXPECT_EQ(s.server.answered(), 200u);
}

TEST(HttpServer, APortInUseIsAnErrorNamingTheAddress)
{
    EchoServer s;
    try {
        HttpServer second(s.server.port(), [](const std::string&) { return HttpResponse{}; });
        FAIL() << "bound a port in use";
    } catch (const HttpError& e) {
        EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(s.server.port())), std::string::npos) << e.what();
    }
}

// A folder shaped like the npm package three, with a link that leads out of it.
std::string fakeThree(const std::string& name)
{
    const fs::path dir = fs::path(::testing::TempDir()) / ("three-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "build");
    fs::create_directories(dir / "examples/jsm/loaders");
    std::ofstream(dir / "package.json") << R"({"name": "three", "version": "0.187.0"})";
    std::ofstream(dir / "build/three.module.js") << "export const REVISION = '187';\n";
    std::ofstream(dir / "examples/jsm/loaders/GLTFLoader.js") << "export class GLTFLoader {}\n";
    std::ofstream(dir.string() + "-secret.txt") << "secret";
    fs::create_symlink(dir.string() + "-secret.txt", dir / "build/out.js");
    return dir.string();
}

Document demo() { return openDocumentFile(std::string(KINEMA_SOURCE_DIR) + "/resources/demo.kinema").doc; }

TEST(PreviewSite, ServesThePageTheExportAndThreeButNothingOutsideThree)
{
    PreviewOptions options;
    options.threeDir = fakeThree("serves");
    options.clip = "look_around";
    const PreviewSite site(demo(), options);
    EXPECT_NE(site.respond("/").body.find("<title>Kinema preview in three.js</title>"), std::string::npos);
    EXPECT_EQ(site.respond("/preview.js").contentType, "text/javascript; charset=utf-8");
    const std::string glb = site.respond("/scene.glb").body;
    ASSERT_GE(glb.size(), 12u);
    EXPECT_EQ(glb.substr(0, 4), "glTF");  // the GLB header, glTF 2.0 section 4.4
    const std::string manifest = site.respond("/preview.json").body;
    EXPECT_NE(manifest.find(R"("start":"look_around")"), std::string::npos) << manifest;
    EXPECT_NE(manifest.find(R"("three":"0.187.0")"), std::string::npos) << manifest;
    EXPECT_EQ(site.respond("/three/build/three.module.js").body, "export const REVISION = '187';\n");
    EXPECT_EQ(site.respond("/three/build/out.js").status, 403);  // a link out of the package
    EXPECT_EQ(site.respond("/three/build/missing.js").status, 404);
    EXPECT_EQ(site.respond("/three/").status, 404);
    EXPECT_EQ(site.respond("/other").status, 404);
}

TEST(PreviewSite, ErrorsNameWhatIsWrong)
{
    auto error = [](const PreviewOptions& options) {
        try {
            PreviewSite site(demo(), options);
        } catch (const PreviewError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    PreviewOptions options;
    options.threeDir = ::testing::TempDir() + "/no-three-here";
    EXPECT_NE(error(options).find("no-three-here/package.json is missing"), std::string::npos) << error(options);
    options.threeDir = fakeThree("errors");
    options.clip = "dance";
    EXPECT_NE(error(options).find("no clip named \"dance\""), std::string::npos);
    options.clip.clear();
    options.graph = "lamp_performance";  // has a mask node: three.js's mixer cannot play it
    EXPECT_NE(error(options).find("node 7 \"arm only\" (mask)"), std::string::npos) << error(options);
    options.graph = "nope";
    EXPECT_NE(error(options).find("no graph named \"nope\""), std::string::npos);
}

TEST(PreviewCli, BadArgumentsAndFilesAreExitStatusTwoWithAMessage)
{
    using clitest::cli;
    const std::string demoPath = std::string(KINEMA_SOURCE_DIR) + "/resources/demo.kinema";
    auto r = cli("preview /nonexistent/x.kinema --no-open");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("/nonexistent/x.kinema"), std::string::npos) << r.err;
    r = cli("preview " + demoPath + " --port 70000 --no-open");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--port"), std::string::npos) << r.err;
    r = cli("preview " + demoPath + " --clip nod --graph nod_look_recipe --no-open");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("not both"), std::string::npos) << r.err;
    r = cli("preview " + demoPath + " --three-dir /nonexistent/three --no-open");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("three.js not found: /nonexistent/three/package.json is missing"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");  // no address is printed when nothing is served
    EchoServer busy;
    r = cli("preview " + demoPath + " --three-dir " + fakeThree("cli") + " --port " + std::to_string(busy.server.port()) + " --no-open");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("127.0.0.1:" + std::to_string(busy.server.port()) + ": Address already in use"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace kinema
