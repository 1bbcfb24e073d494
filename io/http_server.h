#pragma once
// A small HTTP/1.1 server for the three.js preview (docs/PREVIEW.md): 127.0.0.1 only,
// GET and HEAD only, one response per connection (Connection: close). POSIX sockets, no
// library. One thread runs run(); many connections are served at once through poll(), so
// a browser's idle preconnected sockets never hold up the page's other requests. A
// connection that sends no complete request head within 10 s, or more than 16 KiB of
// head, is closed.
#include <atomic>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace kinema {

struct HttpResponse {
    int status = 200;
    std::string contentType = "text/plain; charset=utf-8";
    std::string body;
};

// `path` is the request target's path, percent-decoded, without query or fragment. It
// always starts with '/' and has no "." or ".." segment, NUL or backslash: the server
// answers 400 to any such request before the handler sees it.
using HttpHandler = std::function<HttpResponse(const std::string& path)>;

struct HttpError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class HttpServer {
public:
    // Listens on 127.0.0.1:port; port 0 lets the system pick a free one. Throws HttpError
    // naming the address when it cannot (port in use, no permission).
    HttpServer(std::uint16_t port, HttpHandler handler);
    ~HttpServer();
    HttpServer(const HttpServer&) = delete;
    HttpServer& operator=(const HttpServer&) = delete;

    std::uint16_t port() const { return port_; }
    std::string address() const;  // "http://127.0.0.1:PORT/"

    // Serves until stop() is called. The handler runs on this thread.
    void run();
    // Makes run() return soon. Safe from any thread and from a signal handler (it only
    // writes one byte to a pipe).
    void stop();
    // Requests answered so far (any status).
    std::uint64_t answered() const { return answered_.load(); }

private:
    struct Connection;
    void accept();
    bool readRequest(Connection& c);  // false: close it
    HttpHandler handler_;
    int listen_ = -1;
    int wake_[2] = {-1, -1};
    std::uint16_t port_ = 0;
    std::atomic<std::uint64_t> answered_{0};
};

// The answer to one request head (exposed for tests): status line, headers and body.
std::string httpAnswer(const std::string& head, const HttpHandler& handler);

}  // namespace kinema
