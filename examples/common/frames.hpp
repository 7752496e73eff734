#pragma once
// The soil and the pipe as VTK frames (ParaView .pvd series) every so much simulated time, and the
// run's last state as a frame of its own, which the interval may fall short of.
#include <cmath>
#include <string>

#include <pipedem/pipedem.hpp>

namespace examples {

class Frames {
 public:
  /// Frames `<stem>_<k>.vtu` and `<pipe_stem>_<k>.vtu` in `dir`, every `every_s` from the first
  /// multiple of it at or after `now_s`.
  Frames(const std::string& dir, const std::string& stem, const std::string& pipe_stem, double every_s, double now_s)
      : soil_(dir, stem), pipe_(dir, pipe_stem), every_s_(every_s), next_s_(every_s * std::ceil(now_s / every_s - 1e-9)) {}

  /// Writes a frame of `s` if one is due; true if it did.
  template <class Sim>
  bool observe(const Sim& s) {
    if (s.time_s() < next_s_) return false;
    write(s);
    next_s_ += every_s_;
    return true;
  }
  /// The run's end: its state as the last frame, unless that is the last frame written.
  template <class Sim>
  void last(const Sim& s) {
    if (soil_.last_time_s() < s.time_s()) write(s);
  }

  /// The frames so far and the next one's time, for checkpoints (Checkpoints::track).
  template <class Archive>
  void state(Archive& ar) {
    ar(soil_, pipe_, next_s_);
  }

 private:
  template <class Sim>
  void write(const Sim& s) {
    soil_.write(s.soil.particles, s.time_s());
    pipe_.write(s.pipe(), s.time_s());
  }
  pipedem::io::VtkSeries soil_;
  pipedem::io::PipeVtkSeries pipe_;
  double every_s_, next_s_;
};

}  // namespace examples
