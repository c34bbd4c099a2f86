#pragma once
#include <cstdint>
#include <string>

namespace thicket {

// What an observer reads from a snapshot. The physics module fills only the union of the
// needs of the observers due at an event, so an optional quantity costs nothing when unread.
enum class Need : std::uint32_t {
  positions = 1u << 0,
  velocities = 1u << 1,        // translational and angular
  contacts = 1u << 2,          // the contact list with forces, states and branch vectors
  stress = 1u << 3,            // the stress tensor split into its parts
  // The pairs not touching but inside the lubrication's regularised gap (0 <= h < h_min), with
  // their lubrication normal force: the suspension's near contacts.
  near_contacts = 1u << 4,
};

class Needs {
 public:
  constexpr Needs() = default;
  constexpr Needs(Need n) : bits_(static_cast<std::uint32_t>(n)) {}  // NOLINT: implicit by design
  constexpr Needs operator|(Needs other) const { return from_bits(bits_ | other.bits_); }
  constexpr Needs& operator|=(Needs other) { bits_ |= other.bits_; return *this; }
  constexpr Needs operator&(Needs other) const { return from_bits(bits_ & other.bits_); }  // held by both
  [[nodiscard]] constexpr bool has(Need n) const { return (bits_ & static_cast<std::uint32_t>(n)) != 0; }
  [[nodiscard]] constexpr bool contains(Needs other) const { return (bits_ & other.bits_) == other.bits_; }
  [[nodiscard]] constexpr bool empty() const { return bits_ == 0; }
  [[nodiscard]] constexpr std::uint32_t bits() const { return bits_; }
  [[nodiscard]] std::string describe() const;

 private:
  static constexpr Needs from_bits(std::uint32_t b) { Needs n; n.bits_ = b; return n; }
  std::uint32_t bits_ = 0;
};

constexpr Needs operator|(Need a, Need b) { return Needs(a) | Needs(b); }

}  // namespace thicket
