#include "tools/render_options.h"

namespace hashire::tools {

void addRenderOptions(CLI::App& command, RenderOptions& o, bool oneImage) {
  auto& s = o.settings;
  command.add_option("--width", s.width, "image width in pixels")->capture_default_str();
  command.add_option("--height", s.height, "image height in pixels")->capture_default_str();
  command.add_option("--spp", s.spp, "samples per pixel (powers of two stratify best)")->capture_default_str();
  command.add_option("--bounces", s.bounces, "diffuse bounces after the first hit")->capture_default_str();
  command
      .add_option("--noise-threshold", s.noiseThreshold,
                  "adaptive sampling: stop a pixel below this relative error, 0 = off (--spp is then the most)")
      ->capture_default_str();
  command.add_option("--threads", s.threads, "worker threads, 0 = all cores (the image does not depend on it)")->capture_default_str();
  if (oneImage) {
    // CLI11 would wrap "-1" into 2^64 - 1 for an unsigned option.
    command.add_option("--seed", s.seed, "sampling seed")->capture_default_str()->check([](const std::string& text) {
      return !text.empty() && text[0] == '-' ? std::string("must be a whole number >= 0") : std::string();
    });
    command.add_option("--frame", s.frame, "frame number (decorrelates noise between frames)")->capture_default_str();
  }
  command.add_flag("--float", o.output.floatExr, "write 32-bit float EXR channels instead of half");
  command.add_option("--exposure", o.output.exposureEv, "exposure in stops for PNG/JPEG output")->capture_default_str();
  command
      .add_option("--exr-compression", o.output.exrCompression,
                  "EXR codec: none, rle, zip[:level], zips[:level], piz, pxr24, b44, b44a, dwaa[:quality], dwab[:quality]")
      ->capture_default_str();
  command.add_option("--exr-channels", o.output.exrChannels, "EXR channels: all (every AOV) or rgba (the beauty image alone)")
      ->capture_default_str()
      ->check(CLI::IsMember({"all", "rgba"}));
}

}  // namespace hashire::tools
