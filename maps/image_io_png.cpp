// SPDX-License-Identifier: MIT
// PNG: reading through libpng; writing with row filters and zlib, compressed in parallel bands.
//
// Why our own writer: libpng compresses on one thread, and on a 4096^2 RGB map deflate is most of a
// `relief gen` run. A PNG's image data is one zlib stream, but a stream may be cut into pieces that end with
// a sync flush (byte-aligned, not final) and are concatenated (pigz's method); each piece starts with the
// previous 32 KiB as its dictionary, so matches across the cut are still found. The Adler-32 of the whole
// is combined from the pieces'. The container (IHDR, tEXt, IDAT, IEND with CRCs) is a few lines; the output
// is read back by libpng in the tests.
#include "core/atomic_file.h"
#include "core/error.h"
#include "maps/image_io_internal.h"

#include <png.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>

namespace relief::maps {

namespace {

// ---- reading ----------------------------------------------------------------------------------------------

struct PngSource {
    const std::uint8_t* data = nullptr;
    std::size_t size = 0, pos = 0;
    char message[256] = {};
};

void png_error_handler(png_structp png, png_const_charp msg) {
    auto* src = static_cast<PngSource*>(png_get_error_ptr(png));
    if (src->message[0] == 0) std::snprintf(src->message, sizeof src->message, "%s", msg ? msg : "unknown error");
    png_longjmp(png, 1);
}
void png_warning_handler(png_structp, png_const_charp) {}  // warnings (bad ancillary CRCs, ...): silent

void png_read_from_memory(png_structp png, png_bytep out, size_t n) {
    auto* src = static_cast<PngSource*>(png_get_io_ptr(png));
    if (n > src->size - src->pos) png_error(png, "file is truncated");
    std::memcpy(out, src->data + src->pos, n);
    src->pos += n;
}

struct PngDecoded {
    std::uint32_t width = 0, height = 0;
    int channels = 0, bit_depth = 0;
    std::vector<std::uint8_t>* pixels = nullptr;  // owned by the caller, so longjmp skips no destructor
    std::vector<png_bytep>* rows = nullptr;
    ImageText* text = nullptr;
};

// Only plain data lives in this frame between setjmp and a possible longjmp (libpng's error path); the
// vectors it fills belong to the caller.
bool run_libpng(PngSource& src, PngDecoded& out) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &src, png_error_handler, png_warning_handler);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    png_infop end = png_create_info_struct(png);
    if (!info || !end) {
        png_destroy_read_struct(&png, info ? &info : nullptr, end ? &end : nullptr);
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, &end);
        return false;
    }
    png_set_read_fn(png, &src, png_read_from_memory);
    png_set_user_limits(png, kMaxImageDimension, kMaxImageDimension);
    png_read_info(png, info);
    const int color_type = png_get_color_type(png, info), depth = png_get_bit_depth(png, info);
    if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (color_type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (depth == 16 && std::endian::native == std::endian::little) png_set_swap(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    out.width = png_get_image_width(png, info);
    out.height = png_get_image_height(png, info);
    out.channels = png_get_channels(png, info);
    out.bit_depth = png_get_bit_depth(png, info);
    const size_t rowbytes = png_get_rowbytes(png, info);
    out.pixels->resize(rowbytes * out.height);
    out.rows->resize(out.height);
    for (std::uint32_t y = 0; y < out.height; ++y) (*out.rows)[y] = out.pixels->data() + rowbytes * y;
    png_read_image(png, out.rows->data());
    png_read_end(png, end);
    for (png_infop i : {info, end}) {
        png_textp text = nullptr;
        int n = 0;
        png_get_text(png, i, &text, &n);
        for (int k = 0; k < n; ++k)
            out.text->emplace_back(text[k].key ? text[k].key : "", text[k].text ? std::string(text[k].text, text[k].text_length) : "");
    }
    png_destroy_read_struct(&png, &info, &end);
    return true;
}

// ---- writing ----------------------------------------------------------------------------------------------

void put_be32(std::uint8_t* p, std::uint32_t x) {
    p[0] = std::uint8_t(x >> 24);
    p[1] = std::uint8_t(x >> 16);
    p[2] = std::uint8_t(x >> 8);
    p[3] = std::uint8_t(x);
}

void append_chunk(std::vector<std::uint8_t>& png, const char type[4], const std::uint8_t* data, size_t n) {
    const size_t at = png.size();
    png.resize(at + 12 + n);
    put_be32(&png[at], std::uint32_t(n));
    std::memcpy(&png[at + 4], type, 4);
    if (n) std::memcpy(&png[at + 8], data, n);
    put_be32(&png[at + 8 + n], std::uint32_t(crc32(0, &png[at + 4], uInt(n + 4))));
}

// Paeth's predictor in the branch-free form p - a = b - c, p - b = a - c, p - c = a + b - 2c (so it vectorises).
// 16-bit arithmetic keeps eight lanes per SSE register.
inline std::uint8_t paeth(std::int16_t a, std::int16_t b, std::int16_t c) {
    const std::int16_t pa = std::int16_t(std::abs(b - c)), pb = std::int16_t(std::abs(a - c)), pc = std::int16_t(std::abs(a + b - 2 * c));
    return std::uint8_t(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}
// |filtered byte read as signed|.
inline std::uint32_t magnitude(std::uint8_t d) { return d < 128 ? d : 256u - d; }

// libpng's heuristic cost of one filter on one row: the sum of |filtered byte as signed|. One simple loop per
// filter, so GCC vectorises each; the first bpp bytes have no left neighbour (a = c = 0).
std::uint32_t filter_cost(const std::uint8_t* cur, const std::uint8_t* prev, size_t n, size_t bpp, PngFilter f) {
    std::uint32_t sum = 0;  // at most 128 per byte of a row of at most 2^17 bytes
    switch (f) {
    case PngFilter::None:
        for (size_t i = 0; i < n; ++i) sum += magnitude(cur[i]);
        break;
    case PngFilter::Sub:
        for (size_t i = 0; i < bpp; ++i) sum += magnitude(cur[i]);
        for (size_t i = bpp; i < n; ++i) sum += magnitude(std::uint8_t(cur[i] - cur[i - bpp]));
        break;
    case PngFilter::Up:
        for (size_t i = 0; i < n; ++i) sum += magnitude(std::uint8_t(cur[i] - prev[i]));
        break;
    case PngFilter::Average:
        for (size_t i = 0; i < bpp; ++i) sum += magnitude(std::uint8_t(cur[i] - (prev[i] >> 1)));
        for (size_t i = bpp; i < n; ++i) sum += magnitude(std::uint8_t(cur[i] - ((cur[i - bpp] + prev[i]) >> 1)));
        break;
    case PngFilter::Paeth:
        for (size_t i = 0; i < bpp; ++i) sum += magnitude(std::uint8_t(cur[i] - prev[i]));
        for (size_t i = bpp; i < n; ++i) sum += magnitude(std::uint8_t(cur[i] - paeth(cur[i - bpp], prev[i], prev[i - bpp])));
        break;
    case PngFilter::Adaptive: break;
    }
    return sum;
}

// Filters one row: `cur` and `prev` are raw bytes (`prev` all zeros for row 0), `out` gets the filter
// byte and the filtered row.
void filter_row(const std::uint8_t* cur, const std::uint8_t* prev, size_t n, size_t bpp, PngFilter filter, std::uint8_t* out) {
    bpp = std::min(bpp, n);
    if (filter == PngFilter::Adaptive) {
        std::uint32_t best = ~0u;
        for (PngFilter f : {PngFilter::None, PngFilter::Sub, PngFilter::Up, PngFilter::Average, PngFilter::Paeth}) {
            const std::uint32_t cost = filter_cost(cur, prev, n, bpp, f);
            if (cost < best) {
                best = cost;
                filter = f;
            }
        }
    }
    out[0] = std::uint8_t(int(filter) - 1);
    std::uint8_t* o = out + 1;
    switch (filter) {
    case PngFilter::Adaptive:  // resolved above
    case PngFilter::None: std::memcpy(o, cur, n); break;
    case PngFilter::Sub:
        std::memcpy(o, cur, bpp);
        for (size_t i = bpp; i < n; ++i) o[i] = std::uint8_t(cur[i] - cur[i - bpp]);
        break;
    case PngFilter::Up:
        for (size_t i = 0; i < n; ++i) o[i] = std::uint8_t(cur[i] - prev[i]);
        break;
    case PngFilter::Average:
        for (size_t i = 0; i < bpp; ++i) o[i] = std::uint8_t(cur[i] - (prev[i] >> 1));
        for (size_t i = bpp; i < n; ++i) o[i] = std::uint8_t(cur[i] - ((cur[i - bpp] + prev[i]) >> 1));
        break;
    case PngFilter::Paeth:
        for (size_t i = 0; i < bpp; ++i) o[i] = std::uint8_t(cur[i] - prev[i]);
        for (size_t i = bpp; i < n; ++i) o[i] = std::uint8_t(cur[i] - paeth(cur[i - bpp], prev[i], prev[i - bpp]));
        break;
    }
}

struct Band {
    std::vector<std::uint8_t> chunk;  // a whole IDAT chunk: length, type, data, CRC
    uLong adler = 1;
    size_t length = 0;
};
// ---- Huffman-only deflate ----------------------------------------------------------------------------------
// On filtered photos and noisy maps, literals coded with a per-block Huffman code are all deflate can do
// (LZ77 matches are rare and cost more than they save), and zlib's byte-at-a-time loop for that is most of
// a save. This encoder does the same at a few cycles per byte: a histogram per block of 128 KiB, code lengths
// limited to 15 bits, a dynamic block header (RFC 1951 3.2.7), and a 64-bit bit buffer. Blocks whose code
// would exceed 8 bits per byte are stored instead.

class BitWriter {
public:
    explicit BitWriter(std::uint8_t* out) : out_(out) {}
    void put(std::uint32_t bits, int count) {  // LSB first; count <= 32
        buffer_ |= std::uint64_t(bits) << filled_;
        filled_ += count;
        if (filled_ >= 32) {
            const std::uint32_t word = std::uint32_t(buffer_);
            std::memcpy(out_ + pos_, &word, 4);  // little-endian host: the bytes in stream order
            pos_ += 4;
            buffer_ >>= 32;
            filled_ -= 32;
        }
    }
    void align() {  // pad to a byte boundary and flush
        while (filled_ > 0) {
            out_[pos_++] = std::uint8_t(buffer_);
            buffer_ >>= 8;
            filled_ = std::max(0, filled_ - 8);
        }
        buffer_ = 0;
    }
    void raw(std::uint8_t byte) { out_[pos_++] = byte; }  // only when aligned
    size_t size() const { return pos_; }

private:
    std::uint8_t* out_;
    size_t pos_ = 0;
    std::uint64_t buffer_ = 0;
    int filled_ = 0;
};

// Huffman code lengths for `freq` (zero = unused), none longer than `limit`: optimal lengths from a
// two-queue merge of the sorted leaves; while too long, the counts are halved (keeping every used one >= 1).
void huffman_lengths(const std::uint32_t* freq, int n, int limit, std::uint8_t* lengths) {
    std::vector<std::uint32_t> f(freq, freq + n);
    for (;;) {
        std::vector<int> leaves;
        for (int i = 0; i < n; ++i)
            if (f[size_t(i)]) leaves.push_back(i);
        std::fill(lengths, lengths + n, std::uint8_t(0));
        if (leaves.size() == 1) {
            lengths[leaves[0]] = 1;
            return;
        }
        std::sort(leaves.begin(), leaves.end(), [&](int a, int b) { return f[size_t(a)] < f[size_t(b)]; });
        // Nodes: leaves first, then internal nodes in the order made (their weights never decrease).
        const size_t m = leaves.size();
        std::vector<std::uint64_t> weight(2 * m);
        std::vector<int> parent(2 * m, -1);
        for (size_t i = 0; i < m; ++i) weight[i] = f[size_t(leaves[i])];
        size_t next_leaf = 0, next_node = m, made = m;
        auto take = [&]() {
            if (next_leaf < m && (next_node >= made || weight[next_leaf] <= weight[next_node])) return next_leaf++;
            return next_node++;
        };
        while (made < 2 * m - 1) {
            const size_t a = take(), b = take();
            weight[made] = weight[a] + weight[b];
            parent[a] = parent[b] = int(made);
            ++made;
        }
        std::vector<int> depth(2 * m - 1, 0);
        int longest = 0;
        for (size_t i = 2 * m - 2; i > 0;) {  // from the root down; --i first: i never wraps below 0
            --i;
            depth[i] = depth[size_t(parent[i])] + 1;
            if (i < m) longest = std::max(longest, depth[i]);
        }
        if (longest <= limit) {
            for (size_t i = 0; i < m; ++i) lengths[leaves[i]] = std::uint8_t(depth[i]);
            return;
        }
        for (auto& x : f)
            if (x) x = std::max<std::uint32_t>(1, x >> 1);
    }
}

// Canonical codes, bit-reversed for the LSB-first stream.
void canonical_codes(const std::uint8_t* lengths, int n, std::uint32_t* codes) {
    int count[16] = {};
    for (int i = 0; i < n; ++i) ++count[lengths[i]];
    count[0] = 0;
    std::uint32_t next[16] = {};
    std::uint32_t code = 0;
    for (int bits = 1; bits <= 15; ++bits) {
        code = (code + std::uint32_t(count[bits - 1])) << 1;
        next[bits] = code;
    }
    for (int i = 0; i < n; ++i) {
        const int len = lengths[i];
        if (!len) continue;
        std::uint32_t c = next[len]++, r = 0;
        for (int b = 0; b < len; ++b) r |= ((c >> b) & 1u) << (len - 1 - b);
        codes[i] = r;
    }
}

// Stored blocks (also the sync flush: an empty one, byte-aligned).
void stored_blocks(BitWriter& w, const std::uint8_t* in, size_t n, bool final) {
    do {
        const size_t len = std::min<size_t>(n, 65535);
        const bool last = final && len == n;
        w.put(last ? 1u : 0u, 1);
        w.put(0, 2);
        w.align();
        w.raw(std::uint8_t(len));
        w.raw(std::uint8_t(len >> 8));
        w.raw(std::uint8_t(~len));
        w.raw(std::uint8_t(~len >> 8));
        for (size_t i = 0; i < len; ++i) w.raw(in[i]);
        in += len;
        n -= len;
    } while (n > 0);
}

// A block of literals with its own dynamic Huffman code, or stored when that is smaller.
void huffman_block(BitWriter& w, const std::uint8_t* in, size_t n, bool final) {
    std::uint32_t freq[257] = {};
    for (size_t i = 0; i < n; ++i) ++freq[in[i]];
    freq[256] = 1;  // end of block
    std::uint8_t len[259] = {};
    huffman_lengths(freq, 257, 15, len);
    len[257] = len[258] = 1;  // two distance codes of one bit, unused (zlib does the same, for old inflaters)
    // The code-length code over the 259 lengths (no run-length symbols: the header is ~150 bytes per 128 KiB).
    std::uint32_t cl_freq[19] = {};
    for (int i = 0; i < 259; ++i) ++cl_freq[len[i]];
    int used = 0;
    for (std::uint32_t f : cl_freq) used += f != 0;
    if (used < 2) ++cl_freq[cl_freq[0] ? 1 : 0];  // a code needs two symbols
    std::uint8_t cl_len[19] = {};
    huffman_lengths(cl_freq, 19, 7, cl_len);
    std::uint32_t cl_code[19] = {}, code[259] = {};
    canonical_codes(cl_len, 19, cl_code);
    canonical_codes(len, 257, code);
    static const int kOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
    int hclen = 19;
    while (hclen > 4 && cl_len[kOrder[hclen - 1]] == 0) --hclen;
    std::uint64_t bits = 3 + 5 + 5 + 4 + 3 * std::uint64_t(hclen) + len[256];
    for (int i = 0; i < 259; ++i) bits += cl_len[len[i]];
    for (int i = 0; i < 256; ++i) bits += std::uint64_t(freq[i]) * len[i];
    if (bits > 8 * std::uint64_t(n) + 40) {
        stored_blocks(w, in, n, final);
        return;
    }
    w.put(final ? 1u : 0u, 1);
    w.put(2, 2);  // dynamic Huffman
    w.put(0, 5);  // HLIT: 257 literal/length codes
    w.put(1, 5);  // HDIST: 2 distance codes
    w.put(std::uint32_t(hclen - 4), 4);
    for (int i = 0; i < hclen; ++i) w.put(cl_len[kOrder[i]], 3);
    for (int i = 0; i < 259; ++i) w.put(cl_code[len[i]], cl_len[len[i]]);
    // Two literals per put: at most 30 bits.
    size_t i = 0;
    for (; i + 1 < n; i += 2) w.put(code[in[i]] | code[in[i + 1]] << len[in[i]], len[in[i]] + len[in[i + 1]]);
    if (i < n) w.put(code[in[i]], len[in[i]]);
    w.put(code[256], len[256]);
}

// Raw deflate of one band: literal blocks, then a sync flush (or the final block). Needs 2n + 64 bytes
// plus 5 per 64 KiB at most.
size_t huffman_deflate(const std::uint8_t* in, size_t n, bool final, std::uint8_t* out) {
    BitWriter w(out);
    constexpr size_t kBlock = 128 << 10;
    if (n == 0 && final) {
        stored_blocks(w, in, 0, true);
        return w.size();
    }
    for (size_t at = 0; at < n; at += kBlock) {
        const size_t len = std::min(kBlock, n - at);
        huffman_block(w, in + at, len, final && at + len == n);
    }
    if (!final) stored_blocks(w, in, 0, false);  // sync flush: ends byte-aligned, not final
    w.align();
    return w.size();
}

int zlib_strategy(PngStrategy s) {
    return s == PngStrategy::Rle ? Z_RLE : s == PngStrategy::HuffmanOnly ? Z_HUFFMAN_ONLY : Z_DEFAULT_STRATEGY;
}

// Auto: three samples of up to 64 KiB, each compressed every way; LZ77 must win by 3 % to be worth its time.
// Auto: three samples of filtered rows, each compressed every way; LZ77 must win by 3 % to be worth its time.
PngStrategy choose_strategy(const std::vector<std::uint8_t> samples[3], int level) {
    size_t sizes[3] = {0, 0, 0};
    const PngStrategy kinds[3] = {PngStrategy::HuffmanOnly, PngStrategy::Rle, PngStrategy::Default};
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) {
            std::vector<std::uint8_t> buffer(compressBound(uLong(samples[i].size())));
            z_stream z{};
            deflateInit2(&z, level, Z_DEFLATED, -15, 8, zlib_strategy(kinds[k]));
            z.next_in = const_cast<Bytef*>(samples[i].data());
            z.avail_in = uInt(samples[i].size());
            z.next_out = buffer.data();
            z.avail_out = uInt(buffer.size());
            deflate(&z, Z_FINISH);
            sizes[k] += z.total_out;
            deflateEnd(&z);
        }
    const PngStrategy fast = sizes[1] < sizes[0] ? PngStrategy::Rle : PngStrategy::HuffmanOnly;
    return double(sizes[2]) < 0.97 * double(std::min(sizes[0], sizes[1])) ? PngStrategy::Default : fast;
}

// The rows of an image as PNG bytes (big-endian samples), made on demand so that a map is encoded, filtered
// and compressed band by band without a whole-image copy at any stage.
struct RowSource {
    size_t width = 0, height = 0, channels = 0, bytes_per_sample = 1;
    std::function<void(size_t y, std::uint8_t* dst)> row;
    size_t row_bytes() const { return width * channels * bytes_per_sample; }
};

// Filters rows [first, end) into `out` ((end - first) * (rowbytes + 1) bytes), reading raw rows from `source`.
void filter_rows(const RowSource& source, size_t first, size_t end, PngFilter filter, std::vector<std::uint8_t>& raw, std::uint8_t* out) {
    const size_t rb = source.row_bytes(), bpp = source.channels * source.bytes_per_sample;
    raw.assign((end - first + 1) * rb, 0);  // row first-1 (zeros above the image), then the rows
    if (first > 0) source.row(first - 1, raw.data());
    for (size_t y = first; y < end; ++y) source.row(y, &raw[(y - first + 1) * rb]);
    for (size_t y = first; y < end; ++y)
        filter_row(&raw[(y - first + 1) * rb], &raw[(y - first) * rb], rb, bpp, filter, out + (y - first) * (rb + 1));
}

std::vector<Band> compress_rows(const RowSource& source, const PngOptions& options) {
    const size_t rb = source.row_bytes(), h = source.height, total = h * (rb + 1);
    size_t bands = 1;
    if (options.parallel_above > 0 && total > options.parallel_above) {
        const size_t threads = size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
        bands = std::clamp<size_t>(total / (size_t(1) << 20), 1, 4 * threads);
    }
    bands = std::min(bands, h);
    const size_t rows_per_band = (h + bands - 1) / bands;
    bands = (h + rows_per_band - 1) / rows_per_band;
    const int level = std::clamp(options.compression, 0, 9);
    PngStrategy strategy = options.strategy;
    if (strategy == PngStrategy::Auto) {
        strategy = PngStrategy::Default;
        const size_t rows = std::min(h / 3, std::max<size_t>(1, 65536 / (rb + 1)));
        if (level > 0 && rows > 0 && rows * (rb + 1) >= 1024) {
            std::vector<std::uint8_t> samples[3], raw;
            for (int i = 0; i < 3; ++i) {
                const size_t first = std::min(h - rows, h * size_t(2 * i + 1) / 6);
                samples[i].resize(rows * (rb + 1));
                filter_rows(source, first, first + rows, options.filter, raw, samples[i].data());
            }
            strategy = choose_strategy(samples, level);
        }
    }
    const int z_strategy = zlib_strategy(strategy);
    const bool dictionary = level > 0 && strategy == PngStrategy::Default;
    const size_t dict_rows = dictionary ? (32768 + rb) / (rb + 1) : 0;
    std::vector<Band> out(bands);
    tbb::parallel_for(size_t(0), bands, [&](size_t i) {
        const size_t r0 = i * rows_per_band, r1 = std::min(h, r0 + rows_per_band);
        const bool last = i + 1 == bands;
        // This band's rows, filtered, after up to 32 KiB of the previous band's (the LZ77 dictionary).
        const size_t d0 = r0 - std::min(r0, dict_rows);
        std::vector<std::uint8_t> raw, filtered((r1 - d0) * (rb + 1));
        filter_rows(source, d0, r1, options.filter, raw, filtered.data());
        const size_t before = (r0 - d0) * (rb + 1);
        const std::uint8_t* data = filtered.data() + before;
        const size_t n = filtered.size() - before;
        Band& band = out[i];
        const size_t header = i == 0 ? 2 : 0, trailer = last ? 4 : 0;
        size_t produced = 0;
        if (strategy == PngStrategy::HuffmanOnly && level > 0) {
            band.chunk.resize(8 + header + 2 * n + 5 * (n / 65535 + 2) + 64 + trailer + 4);
            produced = huffman_deflate(data, n, last, band.chunk.data() + 8 + header);
        } else {
            z_stream z{};
            if (deflateInit2(&z, level, Z_DEFLATED, -15, 8, z_strategy) != Z_OK) throw Error("zlib: deflateInit2 failed");
            if (dictionary && before > 0) {
                const size_t dict = std::min<size_t>(before, 32768);
                deflateSetDictionary(&z, data - dict, uInt(dict));
            }
            const size_t bound = deflateBound(&z, uLong(n)) + 64;
            band.chunk.resize(8 + header + bound + trailer + 4);
            z.next_in = const_cast<Bytef*>(data);
            z.avail_in = uInt(n);
            z.next_out = band.chunk.data() + 8 + header;
            z.avail_out = uInt(bound);
            const int rc = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
            produced = bound - z.avail_out;
            deflateEnd(&z);
            if ((last && rc != Z_STREAM_END) || (!last && rc != Z_OK) || z.avail_in != 0) throw Error("zlib: deflate failed");
        }
        band.adler = adler32_z(1, data, n);
        band.length = n;
        if (header) {
            // CMF: deflate, 32 KiB window; FLG: the level class, and a check so that CMF*256+FLG is a multiple of 31.
            const int level_class = level < 2 ? 0 : level < 6 ? 1 : level == 6 ? 2 : 3;
            const int cmf = 0x78, flg0 = level_class << 6;
            band.chunk[8] = std::uint8_t(cmf);
            band.chunk[9] = std::uint8_t(flg0 + (31 - (cmf * 256 + flg0) % 31) % 31);
        }
        band.chunk.resize(8 + header + produced + trailer + 4);
        put_be32(band.chunk.data(), std::uint32_t(header + produced + trailer));
        std::memcpy(band.chunk.data() + 4, "IDAT", 4);
    });
    uLong adler = out[0].adler;
    for (size_t i = 1; i < bands; ++i) adler = adler32_combine(adler, out[i].adler, z_off_t(out[i].length));
    Band& last = out.back();
    put_be32(last.chunk.data() + last.chunk.size() - 8, std::uint32_t(adler));
    tbb::parallel_for(size_t(0), bands, [&](size_t i) {
        Band& b = out[i];
        put_be32(b.chunk.data() + b.chunk.size() - 4, std::uint32_t(crc32(0, b.chunk.data() + 4, uInt(b.chunk.size() - 8))));
    });
    return out;
}

void check_text(const ImageText& text) {
    for (const auto& [key, value] : text) {
        if (key.empty() || key.size() > 79 || key.find('\0') != std::string::npos || value.find('\0') != std::string::npos)
            throw Error("PNG text keyword '" + key + "' is not 1-79 characters without NUL");
    }
}

// A PNG as pieces: signature + IHDR + tEXt, the IDAT chunks, IEND (written one after another, never joined).
struct PngPieces {
    std::vector<std::uint8_t> head;
    std::vector<Band> bands;
    std::vector<std::uint8_t> tail;
};

PngPieces encode_rows(const RowSource& source, const ImageText& text, const PngOptions& options) {
    if (source.width == 0 || source.height == 0) throw Error("cannot encode an empty image as PNG");
    if (source.channels < 1 || source.channels > 4) throw Error("PNG holds 1-4 channels, not " + std::to_string(source.channels));
    if (source.width > 0x7fffffff || source.height > 0x7fffffff) throw Error("image is too large for PNG");
    check_text(text);
    PngPieces png;
    png.head = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::uint8_t ihdr[13];
    static const std::uint8_t kColorType[5] = {0, 0, 4, 2, 6};
    put_be32(ihdr, std::uint32_t(source.width));
    put_be32(ihdr + 4, std::uint32_t(source.height));
    ihdr[8] = std::uint8_t(8 * source.bytes_per_sample);
    ihdr[9] = kColorType[source.channels];
    ihdr[10] = ihdr[11] = ihdr[12] = 0;  // deflate, adaptive filtering, no interlace
    append_chunk(png.head, "IHDR", ihdr, sizeof ihdr);
    for (const auto& [key, value] : text) {
        std::vector<std::uint8_t> data(key.begin(), key.end());
        data.push_back(0);
        data.insert(data.end(), value.begin(), value.end());
        append_chunk(png.head, "tEXt", data.data(), data.size());
    }
    png.bands = compress_rows(source, options);
    append_chunk(png.tail, "IEND", nullptr, 0);
    return png;
}

std::vector<std::uint8_t> join(const PngPieces& png) {
    size_t total = png.head.size() + png.tail.size();
    for (const Band& b : png.bands) total += b.chunk.size();
    std::vector<std::uint8_t> out;
    out.reserve(total);
    out.insert(out.end(), png.head.begin(), png.head.end());
    for (const Band& b : png.bands) out.insert(out.end(), b.chunk.begin(), b.chunk.end());
    out.insert(out.end(), png.tail.begin(), png.tail.end());
    return out;
}

void write_pieces(const std::string& path, const PngPieces& png) {
    write_file_atomically(path, [&](const std::string& temp) {
        std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(temp.c_str(), "wb"), std::fclose);
        if (!f) throw file_error(path, std::string("cannot write (") + std::strerror(errno) + ")");
        auto put = [&](const std::vector<std::uint8_t>& v) {
            if (std::fwrite(v.data(), 1, v.size(), f.get()) != v.size()) throw file_error(path, std::string("write failed (") + std::strerror(errno) + ")");
        };
        put(png.head);
        for (const Band& b : png.bands) put(b.chunk);
        put(png.tail);
        if (std::fflush(f.get()) != 0) throw file_error(path, std::string("write failed (") + std::strerror(errno) + ")");
        const int rc = std::fclose(f.release());
        if (rc != 0) throw file_error(path, std::string("write failed (") + std::strerror(errno) + ")");
    });
}

template <class T>
RowSource rows_of(const Image<T>& image) {
    RowSource s;
    s.width = size_t(std::max(0, image.width));
    s.height = size_t(std::max(0, image.height));
    s.channels = size_t(std::max(0, image.channels));
    s.bytes_per_sample = sizeof(T);
    if (image.empty()) s.width = s.height = 0;
    s.row = [&image, n = s.width * s.channels](size_t y, std::uint8_t* dst) {
        const T* src = image.pixels.data() + y * n;
        if constexpr (sizeof(T) == 1) {
            std::memcpy(dst, src, n);
        } else {
            for (size_t i = 0; i < n; ++i) {
                dst[2 * i] = std::uint8_t(src[i] >> 8);
                dst[2 * i + 1] = std::uint8_t(src[i]);
            }
        }
    };
    return s;
}

PngPieces encode_or_name(const std::string& path, const RowSource& source, const ImageText& text, const PngOptions& options) {
    if (source.width == 0 || source.height == 0) throw file_error(path, "cannot save an empty image");
    try {
        return encode_rows(source, text, options);
    } catch (const relief::Error& e) {
        throw file_error(path, e.what());
    }
}

}  // namespace

LoadedImage detail::decode_png(const std::string& path, const std::uint8_t* data, std::size_t size) {
    PngSource src;
    src.data = data;
    src.size = size;
    std::vector<std::uint8_t> pixels;
    std::vector<png_bytep> rows;
    LoadedImage out;
    PngDecoded d;
    d.pixels = &pixels;
    d.rows = &rows;
    d.text = &out.text;
    if (!run_libpng(src, d)) throw file_error(path, std::string("cannot decode PNG (") + (src.message[0] ? src.message : "libpng failed") + ")");
    check_dimensions(path, d.width, d.height);
    const size_t samples = size_t(d.width) * d.height * size_t(d.channels);
    ImageF img(int(d.width), int(d.height), d.channels);
    if (d.bit_depth == 16) {
        const std::uint16_t* p = reinterpret_cast<const std::uint16_t*>(pixels.data());
        tbb::parallel_for(tbb::blocked_range<size_t>(0, samples, 1 << 16), [&](const tbb::blocked_range<size_t>& r) {
            for (size_t i = r.begin(); i < r.end(); ++i) img.pixels[i] = float(p[i]) * (1.0f / 65535.0f);
        });
    } else {
        tbb::parallel_for(tbb::blocked_range<size_t>(0, samples, 1 << 16), [&](const tbb::blocked_range<size_t>& r) {
            for (size_t i = r.begin(); i < r.end(); ++i) img.pixels[i] = float(pixels[i]) * (1.0f / 255.0f);
        });
    }
    out.image = std::move(img);
    out.bits_per_sample = d.bit_depth == 16 ? 16 : 8;
    out.format = "png";
    return out;
}

std::vector<std::uint8_t> encode_png(const Image8& image, const ImageText& text, const PngOptions& options) {
    return join(encode_rows(rows_of(image), text, options));
}
std::vector<std::uint8_t> encode_png(const Image16& image, const ImageText& text, const PngOptions& options) {
    return join(encode_rows(rows_of(image), text, options));
}

void save_png(const std::string& path, const Image8& image, const ImageText& text, const PngOptions& options) {
    write_pieces(path, encode_or_name(path, rows_of(image), text, options));
}

void save_png16(const std::string& path, const Image16& image, const ImageText& text, const PngOptions& options) {
    write_pieces(path, encode_or_name(path, rows_of(image), text, options));
}

void save_png_rows(const std::string& path, int width, int height, int channels, int bits,
                   const std::function<void(int y, void* row)>& row, const ImageText& text, const PngOptions& options) {
    if (bits != 8 && bits != 16) throw file_error(path, "PNG holds 8 or 16 bits per sample, not " + std::to_string(bits));
    RowSource s;
    s.width = size_t(std::max(0, width));
    s.height = size_t(std::max(0, height));
    s.channels = size_t(std::max(0, channels));
    s.bytes_per_sample = size_t(bits / 8);
    s.row = [&row, bits, n = s.width * s.channels](size_t y, std::uint8_t* dst) {
        row(int(y), dst);
        if (bits == 16) {
            // The callback wrote native uint16 samples: make them big-endian in place.
            for (size_t i = 0; i < n; ++i) {
                std::uint16_t v;
                std::memcpy(&v, dst + 2 * i, 2);
                dst[2 * i] = std::uint8_t(v >> 8);
                dst[2 * i + 1] = std::uint8_t(v);
            }
        }
    };
    write_pieces(path, encode_or_name(path, s, text, options));
}

}  // namespace relief::maps
