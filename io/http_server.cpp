#include "io/http_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <sstream>
#include <vector>

namespace kinema {

namespace {
constexpr std::size_t kMaxHead = 16 * 1024;
constexpr std::size_t kMaxConnections = 128;
constexpr auto kIdle = std::chrono::seconds(10);

using Clock = std::chrono::steady_clock;

const char* reason(int status)
{
    switch (status) {
    case 200: return "OK";
    case 400: return "Bad Request";
    case 403: return "Forbidden";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 431: return "Request Header Fields Too Large";
    case 500: return "Internal Server Error";
    case 505: return "HTTP Version Not Supported";
    default: return "Error";
    }
}

std::string message(int status, const std::string& text, bool head = false, const char* extra = "")
{
    std::ostringstream out;
    out << "HTTP/1.1 " << status << " " << reason(status) << "\r\n"
        << "Content-Type: text/plain; charset=utf-8\r\nContent-Length: " << text.size() << "\r\n"
        << extra << "Connection: close\r\n\r\n";
    if (!head) out << text;
    return out.str();
}

int hexDigit(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// The decoded path, or empty when the target is not a plain absolute path of ours.
std::string decodePath(const std::string& target)
{
    const std::string raw = target.substr(0, target.find_first_of("?#"));
    if (raw.empty() || raw[0] != '/') return {};
    std::string path;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] != '%') {
            path += raw[i];
            continue;
        }
        if (i + 2 >= raw.size() || hexDigit(raw[i + 1]) < 0 || hexDigit(raw[i + 2]) < 0) return {};
        path += static_cast<char>(hexDigit(raw[i + 1]) * 16 + hexDigit(raw[i + 2]));
        i += 2;
    }
    if (path.find('\0') != std::string::npos || path.find('\\') != std::string::npos) return {};
    // No "." or ".." segment: nothing outside what the handler serves can be named.
    std::size_t start = 1;
    while (start <= path.size()) {
        const std::size_t end = std::min(path.find('/', start), path.size());
        const std::string segment = path.substr(start, end - start);
        if (segment == "." || segment == "..") return {};
        start = end + 1;
    }
    return path;
}

void closeFd(int& fd)
{
    if (fd >= 0) ::close(fd);
    fd = -1;
}
}  // namespace

std::string httpAnswer(const std::string& head, const HttpHandler& handler)
{
    const std::string line = head.substr(0, head.find("\r\n"));
    std::istringstream in(line);
    std::string method, target, version, rest;
    if (!(in >> method >> target >> version) || (in >> rest)) return message(400, "malformed request line\n");
    if (version.rfind("HTTP/1.", 0) != 0) return message(505, "HTTP/1.x only\n");
    const bool isHead = method == "HEAD";
    if (method != "GET" && !isHead) return message(405, "GET only\n", false, "Allow: GET, HEAD\r\n");
    const std::string path = decodePath(target);
    if (path.empty()) return message(400, "bad path: " + target + "\n", isHead);
    HttpResponse response;
    try {
        response = handler(path);
    } catch (const std::exception& e) {
        return message(500, std::string(e.what()) + "\n", isHead);
    }
    std::ostringstream out;
    out << "HTTP/1.1 " << response.status << " " << reason(response.status) << "\r\n"
        << "Content-Type: " << response.contentType << "\r\nContent-Length: " << response.body.size() << "\r\n"
        << "Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\n";
    if (!isHead) out << response.body;
    return out.str();
}

struct HttpServer::Connection {
    int fd = -1;
    std::string in;
    std::string out;
    std::size_t sent = 0;
    Clock::time_point deadline;
    bool writing = false;
    bool draining = false;  // answered and shut down for writing: reading until the client closes
};

HttpServer::HttpServer(std::uint16_t port, HttpHandler handler) : handler_(std::move(handler))
{
    const std::string where = "127.0.0.1:" + std::to_string(port);
    if (::pipe2(wake_, O_CLOEXEC | O_NONBLOCK) != 0) throw HttpError(std::string("pipe: ") + std::strerror(errno));
    listen_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (listen_ < 0) throw HttpError(where + ": socket: " + std::strerror(errno));
    const int one = 1;
    ::setsockopt(listen_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(port);
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(listen_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(listen_, 64) != 0) {
        const std::string error = std::strerror(errno);
        closeFd(listen_);
        closeFd(wake_[0]);
        closeFd(wake_[1]);
        throw HttpError(where + ": " + error);
    }
    socklen_t length = sizeof addr;
    ::getsockname(listen_, reinterpret_cast<sockaddr*>(&addr), &length);
    port_ = ntohs(addr.sin_port);
}

HttpServer::~HttpServer()
{
    closeFd(listen_);
    closeFd(wake_[0]);
    closeFd(wake_[1]);
}

std::string HttpServer::address() const { return "http://127.0.0.1:" + std::to_string(port_) + "/"; }

void HttpServer::stop()
{
    const char byte = 1;
    [[maybe_unused]] const ssize_t n = ::write(wake_[1], &byte, 1);
}

void HttpServer::run()
{
    std::vector<Connection> connections;
    for (;;) {
        std::vector<pollfd> fds = {{wake_[0], POLLIN, 0}, {listen_, POLLIN, 0}};
        for (const Connection& c : connections) fds.push_back({c.fd, static_cast<short>(c.writing ? POLLOUT : POLLIN), 0});
        if (::poll(fds.data(), fds.size(), 500) < 0 && errno != EINTR) throw HttpError(std::string("poll: ") + std::strerror(errno));
        if (fds[0].revents) break;
        const auto now = Clock::now();
        for (std::size_t i = 0; i < connections.size(); ++i) {
            Connection& c = connections[i];
            const short events = fds[i + 2].revents;
            bool keep = now < c.deadline && !(events & (POLLERR | POLLNVAL));
            if (keep && c.draining && (events & (POLLIN | POLLHUP))) {
                char sink[4096];
                keep = ::recv(c.fd, sink, sizeof sink, 0) > 0;
            } else if (keep && !c.writing && (events & (POLLIN | POLLHUP))) {
                keep = readRequest(c);
            } else if (keep && c.writing && (events & POLLOUT)) {
                const ssize_t n = ::send(c.fd, c.out.data() + c.sent, c.out.size() - c.sent, MSG_NOSIGNAL);
                if (n > 0) c.sent += static_cast<std::size_t>(n);
                keep = n > 0 || errno == EAGAIN;
                if (keep && c.sent == c.out.size()) {
                    // Closing with unread input would reset the connection and could lose
                    // the answer: half-close, then read until the client closes (or 2 s).
                    ::shutdown(c.fd, SHUT_WR);
                    c.writing = false;
                    c.draining = true;
                    c.deadline = Clock::now() + std::chrono::seconds(2);
                }
            }
            if (!keep) closeFd(c.fd);
        }
        std::erase_if(connections, [](const Connection& c) { return c.fd < 0; });
        if (fds[1].revents & POLLIN) {
            while (connections.size() < kMaxConnections) {
                const int fd = ::accept4(listen_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
                if (fd < 0) break;
                Connection c;
                c.fd = fd;
                c.deadline = Clock::now() + kIdle;
                connections.push_back(std::move(c));
            }
        }
    }
    for (Connection& c : connections) closeFd(c.fd);
    char drain[64];
    while (::read(wake_[0], drain, sizeof drain) > 0) {
    }
}

bool HttpServer::readRequest(Connection& c)
{
    char buffer[4096];
    const ssize_t n = ::recv(c.fd, buffer, sizeof buffer, 0);
    if (n < 0) return errno == EAGAIN || errno == EINTR;
    if (n == 0) return false;  // closed before a whole request
    c.in.append(buffer, static_cast<std::size_t>(n));
    const std::size_t end = c.in.find("\r\n\r\n");
    if (end == std::string::npos) {
        if (c.in.size() <= kMaxHead) return true;
        c.out = message(431, "request head over 16 KiB\n");
    } else {
        c.out = httpAnswer(c.in.substr(0, end + 2), handler_);
    }
    ++answered_;
    c.writing = true;
    c.deadline = Clock::now() + kIdle;
    return true;
}

}  // namespace kinema
