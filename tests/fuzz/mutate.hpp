#pragma once
// A small deterministic mutation engine: the same seed gives the same inputs on every machine
// (no std::uniform_int_distribution, whose output the standard leaves to the library).
// Mutations, stacked one to four at a time: bit flips, interesting bytes and integers
// (little-endian, 1/2/4/8 bytes), small arithmetic, byte runs inserted, ranges deleted,
// duplicated or copied, truncation, splices with another input, and dictionary tokens inserted or
// written over. A checkpoint-shaped input (magic, 8-byte header length, JSON header) has its
// header mutated as text half of the time, with the length field kept right, so that the
// mutations reach the header's parser rather than stopping at the length.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace rsph::fuzz {

using Bytes = std::vector<std::uint8_t>;

class Rng {
public:
    explicit Rng(std::uint64_t seed) : s_(seed) {}
    std::uint64_t next() {  // splitmix64
        std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    std::size_t below(std::size_t n) { return n ? static_cast<std::size_t>(next() % n) : 0; }
    bool one_in(std::size_t n) { return below(n) == 0; }

private:
    std::uint64_t s_;
};

class Mutator {
public:
    Mutator(std::uint64_t seed, std::vector<std::string> dictionary, std::size_t max_size)
        : rng_(seed), dict_(std::move(dictionary)), max_size_(max_size) {}

    Rng& rng() { return rng_; }

    // A new input from `base`, spliced at times with an input of `pool`.
    Bytes mutate(const Bytes& base, const std::vector<Bytes>& pool) {
        Bytes b = base;
        if (checkpoint_header_mutation(b)) return b;
        const std::size_t n = 1 + rng_.below(4);
        for (std::size_t k = 0; k < n; ++k) one(b, pool);
        if (b.size() > max_size_) b.resize(max_size_);
        return b;
    }

    // Only the text mutations (for a checkpoint's JSON header).
    void mutate_text(Bytes& b, const std::vector<Bytes>& pool) {
        const std::size_t n = 1 + rng_.below(3);
        for (std::size_t k = 0; k < n; ++k) {
            switch (rng_.below(6)) {
                case 0: flip_bit(b); break;
                case 1: delete_range(b); break;
                case 2: duplicate_range(b); break;
                case 3: splice(b, pool); break;
                default: token(b); break;
            }
        }
    }

private:
    Rng rng_;
    std::vector<std::string> dict_;
    std::size_t max_size_;

    static constexpr std::uint64_t interesting[] = {0,
                                                    1,
                                                    2,
                                                    3,
                                                    7,
                                                    8,
                                                    16,
                                                    0x7f,
                                                    0x80,
                                                    0xff,
                                                    0x100,
                                                    0x7fff,
                                                    0x8000,
                                                    0xffff,
                                                    0x10000,
                                                    0x7fffffff,
                                                    0x80000000,
                                                    0xffffffff,
                                                    0x100000000ULL,
                                                    0x7fffffffffffffffULL,
                                                    0x8000000000000000ULL,
                                                    0xffffffffffffffffULL,
                                                    0xfffffffffffffffeULL,
                                                    0x7ff0000000000000ULL,   // +inf
                                                    0x7ff8000000000000ULL,   // NaN
                                                    0xfff0000000000000ULL,   // -inf
                                                    0x8000000000000000ULL,   // -0.0
                                                    0x0000000000000001ULL,   // smallest subnormal
                                                    0x7fefffffffffffffULL};  // largest double

    std::size_t pos(const Bytes& b) { return rng_.below(b.size() + 1); }

    void one(Bytes& b, const std::vector<Bytes>& pool) {
        switch (rng_.below(12)) {
            case 0: flip_bit(b); break;
            case 1: set_byte(b); break;
            case 2: integer(b); break;
            case 3: arithmetic(b); break;
            case 4: insert_run(b); break;
            case 5: delete_range(b); break;
            case 6: duplicate_range(b); break;
            case 7: copy_within(b); break;
            case 8: splice(b, pool); break;
            case 9: if (rng_.one_in(4) && !b.empty()) b.resize(rng_.below(b.size())); break;
            default: token(b); break;
        }
    }

    void flip_bit(Bytes& b) {
        if (!b.empty()) b[rng_.below(b.size())] ^= static_cast<std::uint8_t>(1u << rng_.below(8));
    }
    void set_byte(Bytes& b) {
        if (b.empty()) return;
        static constexpr std::uint8_t bytes[] = {0, 1, 0x7f, 0x80, 0xff, '\n', ' ', ':', '"', '\\', '{', '['};
        b[rng_.below(b.size())] = rng_.one_in(2) ? static_cast<std::uint8_t>(rng_.next())
                                                 : bytes[rng_.below(sizeof bytes)];
    }
    void integer(Bytes& b) {
        static constexpr std::size_t widths[] = {1, 2, 4, 8};
        const std::size_t w = widths[rng_.below(4)];
        if (b.size() < w) return;
        std::uint64_t v = interesting[rng_.below(std::size(interesting))];
        if (rng_.one_in(4)) v = ~v + 1;  // negated
        const std::size_t at = rng_.one_in(2) ? rng_.below(b.size() - w + 1) / w * w : rng_.below(b.size() - w + 1);
        for (std::size_t i = 0; i < w; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
    }
    void arithmetic(Bytes& b) {
        const std::size_t w = rng_.one_in(2) ? 1 : 8;
        if (b.size() < w) return;
        const std::size_t at = rng_.below(b.size() - w + 1);
        std::uint64_t v = 0;
        std::memcpy(&v, &b[at], w);
        const std::uint64_t d = 1 + rng_.below(35);
        v = rng_.one_in(2) ? v + d : v - d;
        std::memcpy(&b[at], &v, w);
    }
    void insert_run(Bytes& b) {
        const std::size_t at = pos(b), n = 1 + rng_.below(rng_.one_in(8) ? 256 : 8);
        const std::uint8_t c = static_cast<std::uint8_t>(rng_.next());
        Bytes run(n, c);
        if (rng_.one_in(2))
            for (auto& x : run) x = static_cast<std::uint8_t>(rng_.next());
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), run.begin(), run.end());
    }
    void delete_range(Bytes& b) {
        if (b.empty()) return;
        const std::size_t at = rng_.below(b.size());
        const std::size_t n = 1 + rng_.below(std::min<std::size_t>(b.size() - at, rng_.one_in(8) ? 4096 : 16));
        b.erase(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + n));
    }
    void duplicate_range(Bytes& b) {
        if (b.empty()) return;
        const std::size_t at = rng_.below(b.size());
        const std::size_t n = 1 + rng_.below(std::min<std::size_t>(b.size() - at, 64));
        const Bytes piece(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + n));
        const std::size_t times = 1 + rng_.below(rng_.one_in(8) ? 64 : 2);
        for (std::size_t t = 0; t < times; ++t) b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), piece.begin(), piece.end());
    }
    void copy_within(Bytes& b) {
        if (b.size() < 2) return;
        const std::size_t from = rng_.below(b.size()), to = rng_.below(b.size());
        const std::size_t n = 1 + rng_.below(std::min({b.size() - from, b.size() - to, std::size_t{32}}));
        std::memmove(&b[to], &b[from], n);
    }
    void splice(Bytes& b, const std::vector<Bytes>& pool) {
        if (pool.empty()) return;
        const Bytes& other = pool[rng_.below(pool.size())];
        const std::size_t cut = pos(b), from = rng_.below(other.size() + 1);
        b.resize(cut);
        b.insert(b.end(), other.begin() + static_cast<std::ptrdiff_t>(from), other.end());
    }
    void token(Bytes& b) {
        if (dict_.empty()) return;
        const std::string& t = dict_[rng_.below(dict_.size())];
        const std::size_t at = pos(b);
        if (rng_.one_in(3) && at + t.size() <= b.size())
            std::memcpy(&b[at], t.data(), t.size());
        else
            b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), t.begin(), t.end());
    }

    // magic (8 bytes) | header length (8 bytes, little-endian) | JSON header | particle data
    bool checkpoint_header_mutation(Bytes& b) {
        if (b.size() < 17 || std::memcmp(b.data(), "RSPHCKP", 7) != 0 || b[16] != '{' || !rng_.one_in(2)) return false;
        std::uint64_t len = 0;
        std::memcpy(&len, &b[8], 8);
        if (len > b.size() - 16) return false;
        Bytes header(b.begin() + 16, b.begin() + 16 + static_cast<std::ptrdiff_t>(len));
        const Bytes rest(b.begin() + 16 + static_cast<std::ptrdiff_t>(len), b.end());
        mutate_text(header, {});
        len = header.size();
        b.resize(8);
        for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(len >> (8 * i)));
        b.insert(b.end(), header.begin(), header.end());
        b.insert(b.end(), rest.begin(), rest.end());
        return true;
    }
};

}  // namespace rsph::fuzz
