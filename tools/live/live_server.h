#pragma once
// The HTTP side of `hashire live` (docs/live.md lists the endpoints): one page, its script and
// style, embedded in the binary; commands, state, controls and the recording as JSON and text; the
// frames as a multipart JPEG stream. Every client shares the one session.

#include <atomic>
#include <memory>
#include <string>

#include "sequence/live/live_session.h"
#include "sequence/live/live_view.h"

namespace httplib {
class Server;
}

namespace hashire::tools {

struct LiveServerOptions {
  std::string bind = "127.0.0.1";
  int port = 8080;                  // 0: any free port
  std::string recordPath;           // written after every command and at the end, when given
  double commandsPerSecond = 10.0;  // the most a burst of clients may send; more are answered 429
};

class LiveServer {
 public:
  LiveServer(sequence::LiveSession& session, sequence::LatestFrame& frames, LiveServerOptions options);
  ~LiveServer();
  // Binds (throws UserError when the address or port cannot be had) and returns the port.
  int bind();
  void listen();  // serves until stop()
  void stop();
  // Writes the recording, if a path was given (atomically); warns on stderr when it cannot.
  void saveRecording() const;

 private:
  void routes();
  void keepTake();  // before a restart: the recording so far as FILE.takeN.EXT
  sequence::LiveSession& session_;
  sequence::LatestFrame& frames_;
  LiveServerOptions options_;
  std::unique_ptr<httplib::Server> server_;
  struct RateLimit;
  std::unique_ptr<RateLimit> rate_;
  std::shared_ptr<std::atomic<int>> streams_ = std::make_shared<std::atomic<int>>(0);
  int port_ = 0;
  int takes_ = 0;  // restarts that kept a take
};

}  // namespace hashire::tools
