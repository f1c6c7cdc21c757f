#include "tools/live/live_server.h"

#include <algorithm>
#include <chrono>
#include <mutex>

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
constexpr std::size_t kRecentCommands = 20;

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
  routes();
}

LiveServer::~LiveServer() = default;

void LiveServer::routes() {
  httplib::Server& s = *server_;
  s.Get("/", [](const httplib::Request&, httplib::Response& res) { res.set_content(std::string(kLivePage), "text/html; charset=utf-8"); });
  s.Get("/live.js",
        [](const httplib::Request&, httplib::Response& res) { res.set_content(std::string(kLiveScript), "text/javascript; charset=utf-8"); });
  s.Get("/live.css", [](const httplib::Request&, httplib::Response& res) { res.set_content(std::string(kLiveStyle), "text/css; charset=utf-8"); });

  s.Post("/command", [this](const httplib::Request& req, httplib::Response& res) {
    if (!rate_->take()) return refuse(res, 429, fmt::format("more than {} commands a second: wait a moment", options_.commandsPerSecond));
    try {
      const double time = session_.submit(req.body);
      const auto entry = session_.recent(1).front();
      reply(res, 200, {{"ok", true}, {"time_s", time}, {"input", entry.input}, {"canonical", entry.canonical}});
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
    auto seen = std::make_shared<std::uint64_t>(0);
    res.set_header("Cache-Control", "no-store");
    res.set_chunked_content_provider(
        fmt::format("multipart/x-mixed-replace; boundary={}", kBoundary), [this, seen](std::size_t, httplib::DataSink& sink) {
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
    s.Post(path, wrongMethod("GET")), s.Put(path, wrongMethod("GET")), s.Delete(path, wrongMethod("GET"));
  for (const char* path : {"/command", "/control"})
    s.Get(path, wrongMethod("POST")), s.Put(path, wrongMethod("POST")), s.Delete(path, wrongMethod("POST"));
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (res.status == 404) refuse(res, 404, fmt::format("no such page: {}", req.path));
  });
}

int LiveServer::bind() {
  const int port =
      options_.port == 0 ? server_->bind_to_any_port(options_.bind) : (server_->bind_to_port(options_.bind, options_.port) ? options_.port : -1);
  if (port < 0)
    throw UserError(SourceLocation{{}, 0, 0, "--port"},
                    fmt::format("cannot listen on {}:{} (in use, or not an address of this machine)", options_.bind, options_.port));
  return port;
}

void LiveServer::listen() { server_->listen_after_bind(); }

void LiveServer::stop() { server_->stop(); }

void LiveServer::saveRecording() const {
  if (options_.recordPath.empty()) return;
  try {
    writeFileAtomically(options_.recordPath, session_.recording());
  } catch (const UserError& e) {
    fmt::print(stderr, "hashire: warning: {}\n", e.what());
  }
}

}  // namespace hashire::tools
