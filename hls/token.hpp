// A token of the pass pipeline and its tag (docs/architecture.md, "Cycle
// schedule" and "Overlapped passes"). The reader puts one token per lane into
// the pipe every clock while a frame's passes run: a pixel of a pass (real),
// or a zero between passes (junk, the old flush tokens). The tag travels
// with the word through every register and delay line, so each unit knows
// which pass a word belongs to without a global pass register:
//   real   the word is a pixel of a pass (junk words are zero and are never
//          written back)
//   first  the pass's first pixel: an SDF stage restarts its group count
//          on it, the transfer multiply, the tail and the writer restart
//          their pixel counts
//   slot   which of the two passes that can be in flight it belongs to:
//          the settings (direction, table, tail mode) and the saturation and
//          metric sums of that pass
// In hardware the tag is three more bits beside the data in every pipeline
// register and delay-line word.
#pragma once

#include <cstdint>

#include "fixedpoint/saturation.hpp"

namespace nlcwfs {
namespace hls {

struct Tag {
  bool real = false;
  bool first = false;
  std::uint8_t slot = 0;
};

template <class T>
struct Tagged {
  T v{};
  Tag tag;
};

// The saturation counters of one lane, one per slot: a word's events go to
// the pass it belongs to, so that the events of a pass dropped at the end of
// a frame can be dropped with it.
struct SlotCounters {
  fx::SaturationCounter* slot[2];
  fx::SaturationCounter& of(const Tag& t) const { return *slot[t.slot]; }
};

}  // namespace hls
}  // namespace nlcwfs
