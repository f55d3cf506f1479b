#pragma once
// FNV-1a over raw bytes: the state hash pinned by determinism tests. Any change in any bit of
// the final state changes it; it is not a cryptographic hash and need not be.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>

namespace vbx {

class StateHash {
public:
    void add(std::span<const double> values) {
        for (double v : values) {
            unsigned char bytes[sizeof(double)];
            std::memcpy(bytes, &v, sizeof v);
            for (unsigned char b : bytes) {
                h_ ^= b;
                h_ *= 0x100000001b3ULL;
            }
        }
    }
    std::uint64_t value() const { return h_; }
    std::string hex() const;

private:
    std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

inline std::string StateHash::hex() const {
    static constexpr char digits[] = "0123456789abcdef";
    std::string s(16, '0');
    for (int i = 0; i < 16; ++i) s[static_cast<std::size_t>(15 - i)] = digits[(h_ >> (4 * i)) & 0xf];
    return s;
}

} // namespace vbx
