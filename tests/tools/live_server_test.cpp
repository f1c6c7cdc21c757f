// Every endpoint of `hashire live` over real HTTP (cpp-httplib's client against the server on a free
// port of 127.0.0.1), bad input included; the browser test (tests/live/browser_test.py) drives the page.

#include "tools/live/live_server.h"

#include <atomic>
#include <thread>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include "base/user_error.h"
#include "motion/script/script.h"
#include "renderer/embree_device.h"
#include "sequence/model_loading.h"

namespace hashire::tools {
namespace {

using nlohmann::json;

// A session with a small, fast view, served until the fixture goes.
class LiveServerFixture : public ::testing::Test {
 protected:
  explicit LiveServerFixture(double commandsPerSecond = 20.0)
      : session_(motion::Script{}, sequence::loadRunningModel(sequence::kDefaultModelDir, "default"),
                 sequence::loadJumpingModel(sequence::kDefaultModelDir)),
        server_(session_, frames_, LiveServerOptions{"127.0.0.1", 0, {}, commandsPerSecond}) {
    port_ = server_.bind();
    look_.width = 64, look_.height = 36, look_.stillSpp = 4;
    view_ = std::thread([this] { sequence::runLiveView(device_, session_, look_, frames_, stop_); });
    http_ = std::thread([this] { server_.listen(); });
  }
  ~LiveServerFixture() override {
    stop_ = true;
    view_.join();
    server_.stop();
    http_.join();
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(5, 0);
    return c;
  }
  json post(const std::string& path, const std::string& body, int expectStatus, const char* type = "text/plain") {
    auto res = client().Post(path.c_str(), body, type);
    EXPECT_TRUE(res) << path;
    if (!res) return json();
    EXPECT_EQ(res->status, expectStatus) << path << " " << body.substr(0, 60) << ": " << res->body;
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/json; charset=utf-8");
    return json::parse(res->body);
  }
  json state() {
    auto res = client().Get("/state");
    EXPECT_TRUE(res && res->status == 200);
    return res ? json::parse(res->body) : json();
  }

  render::EmbreeDevice device_;
  sequence::LiveSession session_;
  sequence::LatestFrame frames_;
  LiveServer server_;
  sequence::LiveLook look_;
  std::atomic<bool> stop_{false};
  std::thread view_, http_;
  int port_ = 0;
};

class LiveServerTest : public LiveServerFixture {};

// One command every two seconds, a burst of one: counted, not timed (a command takes well under 2 s,
// even in the sanitized build, so the second of two in a row is refused).
class RateLimitedLiveServerTest : public LiveServerFixture {
 protected:
  RateLimitedLiveServerTest() : LiveServerFixture(0.5) {}
};

TEST_F(LiveServerTest, ThePageAndItsFilesAreServedFromTheBinary) {
  auto page = client().Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<input id=\"command\""), std::string::npos);
  EXPECT_NE(page->body.find("src=\"/stream\""), std::string::npos);
  EXPECT_EQ(page->body.find("http"), std::string::npos);  // nothing fetched from elsewhere
  for (const char* file : {"/live.js", "/live.css"}) {
    auto res = client().Get(file);
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 200) << file;
    EXPECT_GT(res->body.size(), 200u) << file;
  }
}

TEST_F(LiveServerTest, ACommandTakesEffectAndShowsInTheState) {
  const json ok = post("/command", "走れ", 200);
  EXPECT_EQ(ok["ok"], true);
  EXPECT_EQ(ok["canonical"], "走れ");
  EXPECT_TRUE(ok["warnings"].empty()) << ok;  // done as asked
  const json nl = post("/command", "turn slightly left", 200);
  EXPECT_EQ(nl["canonical"], "045左折");
  EXPECT_GT(nl["time_s"].get<double>(), ok["time_s"].get<double>());
  // The state names the command; a frame rendered after it shows it.
  json s = state();
  EXPECT_EQ(s["commands"], 2);
  EXPECT_EQ(s["last_command"], "turn slightly left");
  ASSERT_EQ(s["history"].size(), 2u);
  EXPECT_EQ(s["history"][1]["canonical"], "045左折");
  for (int i = 0; i < 200 && s["frame_commands"] != 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20)), s = state();
  EXPECT_EQ(s["frame_commands"], 2);
  EXPECT_GT(s["frame"].get<int>(), 0);
  // The recording is a script with both, at their times.
  auto script = client().Get("/script");
  ASSERT_TRUE(script);
  EXPECT_NE(script->body.find(" 走れ\n"), std::string::npos);
  EXPECT_NE(script->body.find(" turn slightly left\n"), std::string::npos);
  EXPECT_NO_THROW(motion::parseScript(script->body, "session.txt"));
  auto download = client().Get("/script?download=1");
  ASSERT_TRUE(download);
  EXPECT_EQ(download->get_header_value("Content-Disposition"), "attachment; filename=\"session.txt\"");
}

TEST_F(LiveServerTest, ACommandDoneOtherwiseThanAskedSaysSo) {
  // Standing, a 9.9 m jump is clamped to the jumping model's range, and 走れ during it waits for it
  // to land: warnings, the second with the time it takes effect.
  const json jump = post("/command", "9.9跳躍", 200);
  ASSERT_EQ(jump["warnings"].size(), 1u) << jump;
  EXPECT_NE(jump["warnings"][0].get<std::string>().find("jump distance 9.9 m is outside the jumping model's valid range"), std::string::npos);
  const json run = post("/command", "走れ", 200);
  ASSERT_EQ(run["warnings"].size(), 1u) << run;
  EXPECT_NE(run["warnings"][0].get<std::string>().find("waited for the jump to land: takes effect at "), std::string::npos) << run;
}

TEST_F(LiveServerTest, BadCommandsAnswer400WithTheParsersMessageAndChangeNothing) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"", "command: empty command"},
      {std::string(1 << 20, 'x'), "command: longer than 500 bytes (got 1048576)"},
      {"\xff\xfe", "invalid UTF-8"},
      {"fly", "command: unknown command 'fly' (did you mean"},
      {"1000右折", "'1000右折': the angle before 右折 must be three digits"},
      // A script line pasted whole: the time is the session's.
      {"3.5 走れ", "command: the session gives the time (a command takes effect when it is entered): type '走れ' alone"},
      {"12 turn slightly left", "type 'turn slightly left' alone"},
      {"３．５\u3000走れ", "type '走れ' alone"},  // as a Japanese input method types it
      {"run\nstop", "one line of text"},
  };
  for (const auto& [body, message] : bad) {
    const json r = post("/command", body, 400);
    EXPECT_EQ(r["ok"], false);
    EXPECT_NE(r["error"].get<std::string>().find(message), std::string::npos) << r["error"];
  }
  EXPECT_EQ(state()["commands"], 0);
  EXPECT_EQ(client().Get("/script")->body.find(" fly"), std::string::npos);
}

TEST_F(LiveServerTest, UnknownPathsAndWrongMethodsAreRefused) {
  auto missing = client().Get("/nothing");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_NE(missing->body.find("no such page: /nothing"), std::string::npos);
  auto get = client().Get("/command");
  ASSERT_TRUE(get);
  EXPECT_EQ(get->status, 405);
  EXPECT_EQ(get->get_header_value("Allow"), "POST");
  auto postState = client().Post("/state", "x", "text/plain");
  ASSERT_TRUE(postState);
  EXPECT_EQ(postState->status, 405);
  EXPECT_EQ(postState->get_header_value("Allow"), "GET");
  auto del = client().Delete("/script");
  ASSERT_TRUE(del);
  EXPECT_EQ(del->status, 405);
}

TEST_F(LiveServerTest, ControlsPauseResumeSlowAndRestart) {
  post("/command", "走れ", 200);
  json r = post("/control", R"({"action": "pause"})", 200, "application/json");
  EXPECT_EQ(r["paused"], true);
  const double t = r["time_s"];
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  EXPECT_EQ(state()["time_s"].get<double>(), t);  // the clock stands still
  r = post("/control", R"({"action": "speed", "factor": 0.25})", 200, "application/json");
  EXPECT_EQ(r["speed_factor"], 0.25);
  r = post("/control", R"({"action": "resume"})", 200, "application/json");
  EXPECT_EQ(r["paused"], false);
  r = post("/control", R"({"action": "restart"})", 200, "application/json");
  EXPECT_EQ(r["commands"], 0);
  EXPECT_LT(r["time_s"].get<double>(), 0.5);
  for (const char* body : {"", "[]", R"({"action": 3})", R"({"action": "fly"})", R"({"action": "speed"})", R"({"action": "speed", "factor": 100})"})
    EXPECT_EQ(post("/control", body, 400, "application/json")["ok"], false) << body;
}

TEST_F(LiveServerTest, OtherSitesAndOtherPortsAreRefused) {
  // A page of another site, or a DNS name rebound to 127.0.0.1, is not this server's client.
  auto foreign = client().Post("/control", {{"Origin", "http://evil.example"}}, R"({"action": "pause"})", "text/plain");
  ASSERT_TRUE(foreign);
  EXPECT_EQ(foreign->status, 403);
  auto rebound = client().Get("/state", {{"Host", "evil.example:80"}});
  ASSERT_TRUE(rebound);
  EXPECT_EQ(rebound->status, 403);
  EXPECT_EQ(state()["paused"], false);
  auto own = client().Post("/control", {{"Origin", "http://127.0.0.1:" + std::to_string(port_)}}, R"({"action": "pause"})", "text/plain");
  ASSERT_TRUE(own);
  EXPECT_EQ(own->status, 200);
  // A second server cannot take the port (the library's SO_REUSEPORT would have let it).
  sequence::LiveSession other(motion::Script{}, sequence::loadRunningModel(sequence::kDefaultModelDir, "default"),
                              sequence::loadJumpingModel(sequence::kDefaultModelDir));
  sequence::LatestFrame otherFrames;
  LiveServer second(other, otherFrames, LiveServerOptions{"127.0.0.1", port_, {}, 10.0});
  EXPECT_THROW(second.bind(), UserError);
}

TEST_F(LiveServerTest, WhatTheLibraryRefusesItselfAnswersJsonToo) {
  auto options = client().Options("/command");
  ASSERT_TRUE(options);
  EXPECT_EQ(options->status, 405);
  auto huge = client().Post("/command", std::string(5 << 20, 'x'), "text/plain");
  ASSERT_TRUE(huge);
  EXPECT_EQ(huge->status, 413);
  EXPECT_EQ(json::parse(huge->body)["error"], "the request is larger than 4 MB");
}

TEST_F(LiveServerTest, ACommandTypedWhilePausedIsReportedByTheNextFrame) {
  post("/control", R"({"action": "pause"})", 200, "application/json");
  post("/command", "走れ", 200);
  json s = state();
  for (int i = 0; i < 200 && s["frame_commands"] != 1; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20)), s = state();
  EXPECT_EQ(s["frame_commands"], 1);
  EXPECT_EQ(s["paused"], true);
}

TEST_F(RateLimitedLiveServerTest, TooManyCommandsASecondAreAnswered429) {
  EXPECT_EQ(post("/command", "走れ", 200)["ok"], true);
  const json refused = post("/command", "加速", 429);
  EXPECT_EQ(refused["ok"], false);
  EXPECT_NE(refused["error"].get<std::string>().find("more than 0.5 commands a second"), std::string::npos) << refused["error"];
  EXPECT_EQ(state()["commands"], 1);  // the refused one was not entered
}

// The stream: multipart JPEG parts, each the newest frame; a client that leaves mid-stream costs the
// server nothing, and the others (and new ones) go on.
TEST_F(LiveServerTest, TheStreamSendsNewFramesAndSurvivesAClientThatLeaves) {
  auto readParts = [&](int wanted) {
    int parts = 0;
    std::string buffer;
    httplib::Client c = client();
    c.Get("/stream", [&](const char* data, std::size_t length) {
      buffer.append(data, length);
      for (std::size_t at; (at = buffer.find("\r\n\r\n")) != std::string::npos;) {
        const std::string head = buffer.substr(0, at);
        const auto lengthAt = head.find("Content-Length: ");
        if (lengthAt == std::string::npos) break;
        const std::size_t size = std::stoul(head.substr(lengthAt + 16));
        if (buffer.size() < at + 4 + size + 2) break;
        EXPECT_NE(head.find("--hashireframe"), std::string::npos);
        EXPECT_NE(head.find("Content-Type: image/jpeg"), std::string::npos);
        EXPECT_EQ(static_cast<unsigned char>(buffer[at + 4]), 0xFF);  // a JPEG starts FF D8
        EXPECT_EQ(static_cast<unsigned char>(buffer[at + 5]), 0xD8);
        buffer.erase(0, at + 4 + size + 2);
        ++parts;
      }
      return parts < wanted;  // false: this client hangs up, mid-stream
    });
    return parts;
  };
  post("/command", "走れ", 200);  // a moving runner: new frames keep coming
  EXPECT_EQ(readParts(3), 3);
  std::thread other([&] { EXPECT_EQ(readParts(5), 5); });
  EXPECT_EQ(readParts(4), 4);
  other.join();
  EXPECT_EQ(post("/command", "停止", 200)["ok"], true);  // still serving
  auto frame = client().Get("/frame.jpg");
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->status, 200);
  EXPECT_EQ(frame->get_header_value("Content-Type"), "image/jpeg");
}

}  // namespace
}  // namespace hashire::tools
