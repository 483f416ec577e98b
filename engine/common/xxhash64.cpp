#include "engine/common/xxhash64.h"

#include <bit>
#include <cstring>

#include <fmt/format.h>

namespace intentscope {
namespace {

constexpr std::uint64_t kP1 = 0x9E3779B185EBCA87ULL;
constexpr std::uint64_t kP2 = 0xC2B2AE3D27D4EB4FULL;
constexpr std::uint64_t kP3 = 0x165667B19E3779F9ULL;
constexpr std::uint64_t kP4 = 0x85EBCA77C2B2AE63ULL;
constexpr std::uint64_t kP5 = 0x27D4EB2F165667C5ULL;

// Little-endian loads, as the specification reads its input.
template <typename T>
T Load(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  if constexpr (std::endian::native == std::endian::big) {
    T r = 0;
    for (std::size_t i = 0; i < sizeof v; ++i) r |= static_cast<T>(p[i]) << (8 * i);
    v = r;
  }
  return v;
}

std::uint64_t Round(std::uint64_t acc, std::uint64_t lane) {
  acc += lane * kP2;
  return std::rotl(acc, 31) * kP1;
}

std::uint64_t Merge(std::uint64_t acc, std::uint64_t v) { return (acc ^ Round(0, v)) * kP1 + kP4; }

}  // namespace

std::uint64_t XxHash64(std::string_view bytes, std::uint64_t seed) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  const unsigned char* const end = p + bytes.size();
  std::uint64_t h;
  if (bytes.size() >= 32) {
    std::uint64_t v1 = seed + kP1 + kP2, v2 = seed + kP2, v3 = seed, v4 = seed - kP1;
    for (; end - p >= 32; p += 32) {
      v1 = Round(v1, Load<std::uint64_t>(p));
      v2 = Round(v2, Load<std::uint64_t>(p + 8));
      v3 = Round(v3, Load<std::uint64_t>(p + 16));
      v4 = Round(v4, Load<std::uint64_t>(p + 24));
    }
    h = std::rotl(v1, 1) + std::rotl(v2, 7) + std::rotl(v3, 12) + std::rotl(v4, 18);
    h = Merge(Merge(Merge(Merge(h, v1), v2), v3), v4);
  } else {
    h = seed + kP5;
  }
  h += bytes.size();
  for (; end - p >= 8; p += 8) h = std::rotl(h ^ Round(0, Load<std::uint64_t>(p)), 27) * kP1 + kP4;
  if (end - p >= 4) {
    h = std::rotl(h ^ (Load<std::uint32_t>(p) * kP1), 23) * kP2 + kP3;
    p += 4;
  }
  for (; p < end; ++p) h = std::rotl(h ^ (*p * kP5), 11) * kP1;
  h ^= h >> 33;
  h *= kP2;
  h ^= h >> 29;
  h *= kP3;
  h ^= h >> 32;
  return h;
}

std::string XxHash64Hex(std::string_view bytes) { return fmt::format("{:016x}", XxHash64(bytes)); }

}  // namespace intentscope
