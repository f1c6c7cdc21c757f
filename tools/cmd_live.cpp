// hashire live [SCRIPT [--at SECONDS|end]] [--port P] [--bind ADDR] [--width W --height H] [--spp N] [--record FILE]:
// the paper's interactive screen as a local web page (docs/live.md). Ctrl-C stops it and keeps the
// recording.

#include <atomic>
#include <charconv>
#include <cmath>
#include <thread>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/user_error.h"
#include "renderer/embree_device.h"
#include "renderer/image_library.h"
#include "renderer/render_settings.h"
#include "sequence/live/live_session.h"
#include "sequence/live/live_view.h"
#include "sequence/loaded_script.h"
#include "sequence/model_loading.h"
#include "tools/interruption.h"
#include "tools/live/live_server.h"
#include "tools/subcommands.h"

namespace hashire::tools {

namespace {

struct Args {
  std::string script;
  std::string at;  // --at: seconds into the script, or "end"
  std::string models = sequence::kDefaultModelDir;
  LiveServerOptions server;
  sequence::LiveLook look;
};

// --at: a time in the script (seconds, 0 to its last command's), or `end` for its last command's.
double startTime(const Args& a, const motion::Script& script) {
  const double last = script.events.empty() ? 0.0 : script.events.back().time;
  if (a.at.empty()) return 0.0;
  if (a.at == "end") return last;
  const SourceLocation where{{}, 0, 0, "--at"};
  double seconds = 0.0;
  const char* end = a.at.data() + a.at.size();
  const auto [stop, error] = std::from_chars(a.at.data(), end, seconds);
  if (error != std::errc() || stop != end || !std::isfinite(seconds))
    throw UserError(where, fmt::format("expected seconds or `end` (got \"{}\")", a.at));
  if (seconds < 0.0 || seconds > last)
    throw UserError(where, fmt::format("must be from 0 to the script's last command, at {} s (got {})", last, a.at));
  return seconds;
}

// The session's starting point: a script's settings and commands, or the defaults and none.
sequence::LiveSession startSession(const Args& a) {
  if (a.script.empty()) {
    if (!a.at.empty()) throw UserError(SourceLocation{{}, 0, 0, "--at"}, "needs a SCRIPT to start into");
    motion::Script empty;
    empty.file = "live";
    const std::string form = sequence::resolveRunningForm(a.models, empty.settings.model);
    return sequence::LiveSession(std::move(empty), sequence::loadRunningModel(a.models, form), sequence::loadJumpingModel(a.models));
  }
  sequence::LoadedScript loaded = sequence::oneRunner(sequence::loadScript(a.script, a.models));
  if (!loaded.race.solo())  // the page drives one runner
    throw UserError(SourceLocation{a.script, loaded.race[0].script().runnerLine, 1, {}},
                    fmt::format("live drives one runner, and this is a race of {}: start it from one runner's script", loaded.race.size()));
  const double at = startTime(a, loaded.script());
  return sequence::LiveSession(loaded.script(), loaded.runningModel(), loaded.jumpingModel(), sequence::LiveSession::steadySeconds, at);
}

int run(const Args& a) {
  render::RenderSettings size;
  size.width = a.look.width, size.height = a.look.height, size.spp = a.look.stillSpp;
  try {
    render::validate(size);
  } catch (const UserError& e) {
    // Two options set samples here: name the one the limit is about.
    if (e.where().field != "spp") throw;
    throw UserError(SourceLocation{{}, 0, 0, "--still-spp"}, e.message());
  }
  if (a.look.movingSpp < 1 || a.look.movingSpp > a.look.stillSpp)
    throw UserError(SourceLocation{{}, 0, 0, "--spp"}, fmt::format("must be from 1 to --still-spp ({}) (got {})", a.look.stillSpp, a.look.movingSpp));
  if (!a.server.recordPath.empty()) ensureOutputFolder(a.server.recordPath);
  // Every frame is a JPEG, which the image library encodes (renderer/image_library.h): it is loaded
  // first, so that a missing library is the command's error before anything starts. Loading it on a
  // thread of its own beside the script and the timeline was measured slower on this 2-core machine
  // (BENCHMARKS.md, "Process start").
  render::imageLibrary();
  sequence::LiveSession session = startSession(a);
  sequence::LatestFrame frames;
  LiveServer server(session, frames, a.server);
  const int port = server.bind();
  const render::EmbreeDevice device;
  const InterruptionGuard interruption;
  std::thread view([&] { sequence::runLiveView(device, session, a.look, frames, interruption.flag()); });
  std::thread http([&] { server.listen(); });
  if (a.server.bind != "127.0.0.1" && a.server.bind != "localhost" && a.server.bind != "::1")
    fmt::print(stderr, "hashire: warning: listening on {}: anyone who can reach it can drive this session\n", a.server.bind);
  fmt::print("hashire live: open http://{}:{}/  (Ctrl-C to stop)\n", a.server.bind == "0.0.0.0" ? "127.0.0.1" : a.server.bind, port);
  std::fflush(stdout);
  while (!interruption.raised()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  // The session ends at the signal: the clock stops and the recording is kept before anything that
  // may take a moment (a second Ctrl-C then loses nothing).
  session.pause();
  server.saveRecording();
  view.join();  // the view closes the frames, which ends every stream
  server.stop();
  http.join();
  server.saveRecording();
  if (!a.server.recordPath.empty()) fmt::print("hashire live: the session is in {}\n", a.server.recordPath);
  return 0;
}

}  // namespace

Runner addLive(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("live", "type commands and watch the ray-traced runner obey them, in a web page");
  cmd->add_option("script", args->script, "a command script to start from (it plays, then you type on)");
  cmd->add_option("--at", args->at, "start this many seconds into SCRIPT, as if it had played so far (`end`: at its last command)");
  cmd->add_option("--port", args->server.port, "the HTTP port (0: any free one)")->capture_default_str()->check(CLI::Range(0, 65535));
  cmd->add_option("--bind", args->server.bind, "the address to listen on (only this machine by default)")->capture_default_str();
  cmd->add_option("--width", args->look.width, "view width in pixels")->capture_default_str();
  cmd->add_option("--height", args->look.height, "view height in pixels")->capture_default_str();
  cmd->add_option("--spp", args->look.movingSpp, "samples per pixel of a frame while the runner moves")->capture_default_str();
  cmd->add_option("--still-spp", args->look.stillSpp, "what a still view is refined to")->capture_default_str();
  cmd->add_option("--record", args->server.recordPath, "keep the session as a command script (written after every command)");
  cmd->add_option("--models", args->models, "folder of fitted model files")->capture_default_str();
  return [cmd, args] { return cmd->parsed() ? run(*args) : -1; };
}

}  // namespace hashire::tools
