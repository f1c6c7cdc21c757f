#include "tools/live/live_server.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <mutex>

#include <netdb.h>

#include <fmt/format.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include "base/atomic_file.h"
#include "base/user_error.h"
#include "motion/commands/command.h"
#include "tools/live/web_assets.h"

namespace hashire::tools {

using nlohmann::json;

namespace {

constexpr const char* kBoundary = "hashireframe";
constexpr std::size_t kWorkers = 48;  // requests served at once (each open stream holds one)
constexpr int kMaxStreams = 32;       // open streams at once; more are answered 503
constexpr std::size_t kRecentCommands = 20;
constexpr int kStreamSendBufferBytes = 64 << 10;  // about two frames of 640×360 JPEG

// Whether `host` is an address or a name getaddrinfo knows (what the library binds to).
bool resolves(const std::string& host) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  addrinfo* found = nullptr;
  const int error = ::getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (found) ::freeaddrinfo(found);
  return error == 0;
}

void reply(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(), "application/json; charset=utf-8");
}

void refuse(httplib::Response& res, int status, const std::string& why) { reply(res, status, {{"ok", false}, {"error", why}}); }

json statusJson(const sequence::LiveSession& session, const sequence::LatestFrame& frames) {
  const sequence::LiveStatus s = session.status();
  const auto frame = frames.newest();
  json history = json::array();
  for (const auto& e : session.recent(kRecentCommands)) history.push_back({{"time_s", e.time}, {"input", e.input}, {"canonical", e.canonical}});
  return {{"ok", true},
          {"time_s", s.time},
          {"paused", s.paused},
          {"speed_factor", s.speedFactor},
          {"commands", s.commands},
          {"last_command", s.lastInput},
          // The runner as the newest frame shows it (the frame the viewer is looking at).
          {"frame", frame ? frame->number : 0},
          {"frame_time_s", frame ? frame->status.time : 0.0},
          {"frame_commands", frame ? frame->status.commands : 0},
          {"state", frame ? frame->state : std::string("starting")},
          {"speed_kmh", frame ? frame->speedKmh : 0.0},
          {"heading_deg", frame ? frame->headingDeg : 0.0},
          {"spp", frame ? frame->spp : 0},
          {"history", history}};
}

}  // namespace

// A token bucket shared by every client: commands typed by people come a few a second.
struct LiveServer::RateLimit {
  std::mutex mutex;
  double tokens, capacity, perSecond;
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  // Bursts of two seconds' worth, and at least one command.
  explicit RateLimit(double rate) : tokens(std::max(1.0, 2 * rate)), capacity(std::max(1.0, 2 * rate)), perSecond(rate) {}
  bool take() {
    std::lock_guard lock(mutex);
    const auto now = std::chrono::steady_clock::now();
    tokens = std::min(capacity, tokens + std::chrono::duration<double>(now - last).count() * perSecond);
    last = now;
    if (tokens < 1.0) return false;
    tokens -= 1.0;
    return true;
  }
};

LiveServer::LiveServer(sequence::LiveSession& session, sequence::LatestFrame& frames, LiveServerOptions options)
    : session_(session),
      frames_(frames),
      options_(std::move(options)),
      server_(std::make_unique<httplib::Server>()),
      rate_(std::make_unique<RateLimit>(options_.commandsPerSecond)) {
  // A command is short; a megabyte is read (to be refused with a message), not cut off by the socket.
  server_->set_payload_max_length(4 << 20);
  // Every open page holds a worker for its stream: more workers than the library's 8, and a client
  // that stops sending mid-request is dropped after a few seconds instead of holding one.
  server_->new_task_queue = [] { return new httplib::ThreadPool(kWorkers); };
  server_->set_read_timeout(5, 0);
  // An idle keep-alive connection (a page between polls) holds its worker this long, and so delays
  // the server's stop by at most this: the page polls every 200 ms, so a second is plenty.
  server_->set_keep_alive_timeout(1);
  // Only SO_REUSEADDR: the library also sets SO_REUSEPORT, which let a second `hashire live` share a
  // port with the first (each client then met one session or the other).
  // A small send buffer: a slow viewer's stream blocks after a frame or two in flight, and then gets
  // the newest frame, instead of the kernel queueing seconds of old ones for it.
  server_->set_socket_options([](socket_t socket) {
    int yes = 1, sendBuffer = kStreamSendBufferBytes;
    ::setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, reinterpret_cast<const void*>(&yes), sizeof(yes));
    ::setsockopt(socket, SOL_SOCKET, SO_SNDBUF, reinterpret_cast<const void*>(&sendBuffer), sizeof(sendBuffer));
  });
  routes();
}

LiveServer::~LiveServer() = default;

void LiveServer::routes() {
  httplib::Server& s = *server_;
  // Another web page the user has open must not drive the session (a text/plain POST needs no
  // preflight) nor read it through a rebound DNS name: the Host must be this server's, and an
  // Origin, when a browser sends one, too.
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    const auto ours = [this](const std::string& host) {
      const std::string port = fmt::format(":{}", port_);
      for (const std::string& name : {std::string("127.0.0.1"), std::string("localhost"), std::string("[::1]"), options_.bind})
        if (host.size() == name.size() + port.size() && host.starts_with(name) && host.ends_with(port)) return true;
      return options_.bind == "0.0.0.0" || options_.bind == "::";  // listening everywhere: any name reaches it
    };
    const std::string origin = req.get_header_value("Origin");
    const std::string host = req.get_header_value("Host");
    if (!ours(host) || (!origin.empty() && !(origin.starts_with("http://") && ours(origin.substr(7))))) {
      refuse(res, 403, "this page belongs to another site (Host or Origin is not this server's)");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  s.Get("/", [](const httplib::Request&, httplib::Response& res) { res.set_content(std::string(kLivePage), "text/html; charset=utf-8"); });
  s.Get("/live.js",
        [](const httplib::Request&, httplib::Response& res) { res.set_content(std::string(kLiveScript), "text/javascript; charset=utf-8"); });
  s.Get("/live.css", [](const httplib::Request&, httplib::Response& res) { res.set_content(std::string(kLiveStyle), "text/css; charset=utf-8"); });

  s.Post("/command", [this](const httplib::Request& req, httplib::Response& res) {
    if (!rate_->take()) return refuse(res, 429, fmt::format("more than {} commands a second: wait a moment", options_.commandsPerSecond));
    try {
      std::vector<std::string> warnings;
      const sequence::LiveEntry entered = session_.submit(req.body, &warnings);
      reply(res, 200, {{"ok", true}, {"time_s", entered.time}, {"input", entered.input}, {"canonical", entered.canonical}, {"warnings", warnings}});
      saveRecording();
    } catch (const UserError& e) {
      refuse(res, 400, e.what());
    }
  });

  s.Get("/state", [this](const httplib::Request&, httplib::Response& res) { reply(res, 200, statusJson(session_, frames_)); });

  s.Get("/frame.jpg", [this](const httplib::Request&, httplib::Response& res) {
    const auto frame = frames_.waitNewer(0, std::chrono::milliseconds(2000));
    if (!frame) return refuse(res, 503, "no frame yet");
    res.set_header("X-Hashire-Frame", std::to_string(frame->number));
    res.set_content(std::string(frame->jpeg.begin(), frame->jpeg.end()), "image/jpeg");
  });

  // The view: each part is the newest frame when it is sent, so a slow client skips frames
  // instead of falling behind. Its headers say which frame and which session time it shows.
  s.Get("/stream", [this](const httplib::Request&, httplib::Response& res) {
    if (streams_->load() >= kMaxStreams) return refuse(res, 503, fmt::format("{} views are open already: close one", kMaxStreams));
    auto seen = std::make_shared<std::uint64_t>(0);
    // Counted while the stream is open (the provider lives as long as the response).
    ++*streams_;
    auto open = std::shared_ptr<void>(nullptr, [streams = streams_](void*) { --*streams; });
    res.set_header("Cache-Control", "no-store");
    res.set_chunked_content_provider(
        fmt::format("multipart/x-mixed-replace; boundary={}", kBoundary), [this, seen, open](std::size_t, httplib::DataSink& sink) {
          const auto frame = frames_.waitNewer(*seen, std::chrono::milliseconds(1000));
          if (frames_.closed()) {
            sink.done();
            return false;
          }
          if (!frame) return sink.is_writable();  // nothing new: ask again (and notice a client that left)
          *seen = frame->number;
          const std::string head = fmt::format(
              "--{}\r\nContent-Type: image/jpeg\r\nContent-Length: {}\r\nX-Hashire-Frame: {}\r\nX-Hashire-Time: {}\r\nX-Hashire-Commands: {}\r\n\r\n",
              kBoundary, frame->jpeg.size(), frame->number, frame->status.time, frame->status.commands);
          return sink.write(head.data(), head.size()) && sink.write(reinterpret_cast<const char*>(frame->jpeg.data()), frame->jpeg.size()) &&
                 sink.write("\r\n", 2);
        });
  });

  s.Get("/script", [this](const httplib::Request& req, httplib::Response& res) {
    if (req.has_param("download")) res.set_header("Content-Disposition", "attachment; filename=\"session.txt\"");
    res.set_content(session_.recording(), "text/plain; charset=utf-8");
  });

  s.Post("/control", [this](const httplib::Request& req, httplib::Response& res) {
    const json body = json::parse(req.body, nullptr, false);
    if (!body.is_object() || !body.contains("action") || !body["action"].is_string())
      return refuse(res, 400, R"(expected a JSON object {"action": "pause" | "resume" | "restart" | "speed", "factor": F})");
    const std::string action = body["action"];
    try {
      if (action == "pause") {
        session_.pause();
      } else if (action == "resume") {
        session_.resume();
      } else if (action == "restart") {
        keepTake();
        session_.restart();
        saveRecording();
      } else if (action == "speed") {
        if (!body.contains("factor") || !body["factor"].is_number()) return refuse(res, 400, "speed: give \"factor\", a number from 0.05 to 4");
        session_.setSpeedFactor(body["factor"].get<double>());
      } else {
        return refuse(res, 400, fmt::format("unknown action '{}' (pause, resume, restart or speed)", action));
      }
    } catch (const UserError& e) {
      return refuse(res, 400, e.what());
    }
    reply(res, 200, statusJson(session_, frames_));
  });

  // The right path with the wrong method says which methods it takes; anything else is not here.
  const auto wrongMethod = [](const char* allowed) {
    return [allowed](const httplib::Request& req, httplib::Response& res) {
      res.set_header("Allow", allowed);
      refuse(res, 405, fmt::format("{} takes {}", req.path, allowed));
    };
  };
  for (const char* path : {"/", "/live.js", "/live.css", "/state", "/frame.jpg", "/stream", "/script"})
    s.Post(path, wrongMethod("GET")), s.Put(path, wrongMethod("GET")), s.Patch(path, wrongMethod("GET")), s.Delete(path, wrongMethod("GET")),
        s.Options(path, wrongMethod("GET"));
  for (const char* path : {"/command", "/control"})
    s.Get(path, wrongMethod("POST")), s.Put(path, wrongMethod("POST")), s.Patch(path, wrongMethod("POST")), s.Delete(path, wrongMethod("POST")),
        s.Options(path, wrongMethod("POST"));
  // Whatever the library refuses itself (a body too large, a request it cannot read) answers JSON too.
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (res.status == 404) return refuse(res, 404, fmt::format("no such page: {}", req.path));
    if (!res.body.empty()) return;
    const int status = res.status;
    refuse(res, status, status == 413 ? "the request is larger than 4 MB" : fmt::format("the request could not be read (HTTP {})", status));
  });
}

int LiveServer::bind() {
  const int port =
      options_.port == 0 ? server_->bind_to_any_port(options_.bind) : (server_->bind_to_port(options_.bind, options_.port) ? options_.port : -1);
  port_ = port;
  if (port < 0 && !resolves(options_.bind))
    throw UserError(SourceLocation{{}, 0, 0, "--bind"}, fmt::format("'{}' is no address or host name this machine can resolve", options_.bind));
  if (port < 0)
    throw UserError(SourceLocation{{}, 0, 0, "--port"},
                    fmt::format("cannot listen on {}:{} (in use, or not an address of this machine)", options_.bind, options_.port));
  return port;
}

void LiveServer::listen() { server_->listen_after_bind(); }

void LiveServer::stop() { server_->stop(); }

void LiveServer::keepTake() {
  if (options_.recordPath.empty() || session_.status().typed == 0) return;
  // session.txt → session.take1.txt, take2, …: a restart does not lose what was recorded.
  const std::filesystem::path path(options_.recordPath);
  const std::string take = (path.parent_path() / fmt::format("{}.take{}{}", path.stem().string(), ++takes_, path.extension().string())).string();
  try {
    writeFileAtomically(take, session_.recording());
    fmt::print(stderr, "hashire live: restarted; the take before is in {}\n", take);
  } catch (const UserError& e) {
    fmt::print(stderr, "hashire: warning: {}\n", e.what());
  }
}

void LiveServer::saveRecording() const {
  if (options_.recordPath.empty()) return;
  try {
    writeFileAtomically(options_.recordPath, session_.recording());
  } catch (const UserError& e) {
    fmt::print(stderr, "hashire: warning: {}\n", e.what());
  }
}

}  // namespace hashire::tools
