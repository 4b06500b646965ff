// The 16-bit words of one AXI4-Stream beat of rtl/nlcwfs_top.sv (word k in
// tdata bits [16k +: 16], docs/architecture.md "Lanes") in and out of the
// C++ type Verilator gives the port: an integer up to 64 bits (L <= 4), a
// VlWide array of 32-bit words beyond (L = 8: 128 bits, L = 16: 256 bits).
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "verilated.h"

namespace nlcwfs {
namespace cosim {

template <class T>
struct IsVlWide : std::false_type {};
template <std::size_t W>
struct IsVlWide<VlWide<W>> : std::true_type {};

// All bits zero.
template <class T>
void clear_tdata(T& d) {
  if constexpr (IsVlWide<T>::value) {
    for (auto& w : d.m_storage) w = 0;
  } else {
    d = 0;
  }
}

// Word k of the beat set to v (the other words as they were).
template <class T>
void set_tdata_word(T& d, int k, std::uint16_t v) {
  if constexpr (IsVlWide<T>::value) {
    static_assert(sizeof(d.m_storage[0]) == 4, "VlWide holds 32-bit words");
    const int word = k / 2, shift = 16 * (k % 2);
    d.m_storage[word] = (d.m_storage[word] & ~(0xffffu << shift)) | (std::uint32_t(v) << shift);
  } else {
    static_assert(std::is_integral_v<T>, "a tdata port is an integer or a VlWide");
    const auto mask = static_cast<std::uint64_t>(0xffffu) << (16 * k);
    d = static_cast<T>((static_cast<std::uint64_t>(d) & ~mask) | (static_cast<std::uint64_t>(v) << (16 * k)));
  }
}

// Word k of the beat.
template <class T>
std::uint16_t tdata_word(const T& d, int k) {
  if constexpr (IsVlWide<T>::value) {
    return static_cast<std::uint16_t>(d.m_storage[k / 2] >> (16 * (k % 2)));
  } else {
    return static_cast<std::uint16_t>(static_cast<std::uint64_t>(d) >> (16 * k));
  }
}

}  // namespace cosim
}  // namespace nlcwfs
