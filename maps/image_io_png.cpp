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

int zlib_strategy(PngStrategy s) {
    return s == PngStrategy::Rle ? Z_RLE : s == PngStrategy::HuffmanOnly ? Z_HUFFMAN_ONLY : Z_DEFAULT_STRATEGY;
}

// Auto: three samples of up to 64 KiB, each compressed every way; LZ77 must win by 3 % to be worth its time.
PngStrategy choose_strategy(const std::uint8_t* data, size_t size, int level) {
    const size_t piece = std::min<size_t>(size / 3, 65536);
    if (piece < 1024) return PngStrategy::Default;
    std::vector<std::uint8_t> buffer(compressBound(uLong(piece)));
    size_t sizes[3] = {0, 0, 0};
    const PngStrategy kinds[3] = {PngStrategy::HuffmanOnly, PngStrategy::Rle, PngStrategy::Default};
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) {
            z_stream z{};
            deflateInit2(&z, level, Z_DEFLATED, -15, 8, zlib_strategy(kinds[k]));
            z.next_in = const_cast<Bytef*>(data + size * size_t(2 * i + 1) / 6 - piece / 2);
            z.avail_in = uInt(piece);
            z.next_out = buffer.data();
            z.avail_out = uInt(buffer.size());
            deflate(&z, Z_FINISH);
            sizes[k] += z.total_out;
            deflateEnd(&z);
        }
    const PngStrategy fast = sizes[1] < sizes[0] ? PngStrategy::Rle : PngStrategy::HuffmanOnly;
    return double(sizes[2]) < 0.97 * double(std::min(sizes[0], sizes[1])) ? PngStrategy::Default : fast;
}

// Deflates `data` in bands into IDAT chunks; returns them and the whole stream's Adler-32.
std::vector<Band> deflate_bands(const std::uint8_t* data, size_t size, const PngOptions& options, bool with_header) {
    size_t bands = 1;
    if (options.parallel_above > 0 && size > options.parallel_above) {
        const size_t threads = size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
        bands = std::clamp<size_t>(size / (size_t(1) << 20), 1, 4 * threads);
    }
    const size_t step = (size + bands - 1) / bands;
    std::vector<Band> out(bands);
    const int level = std::clamp(options.compression, 0, 9);
    const PngStrategy strategy = options.strategy == PngStrategy::Auto && level > 0 ? choose_strategy(data, size, level) : options.strategy;
    const int z_strategy = zlib_strategy(strategy);
    tbb::parallel_for(size_t(0), bands, [&](size_t i) {
        const size_t begin = std::min(size, i * step), end = std::min(size, begin + step);
        const bool last = i + 1 == bands;
        z_stream z{};
        if (deflateInit2(&z, level, Z_DEFLATED, -15, 8, z_strategy) != Z_OK) throw Error("zlib: deflateInit2 failed");
        if (begin > 0 && z_strategy == Z_DEFAULT_STRATEGY) {
            const size_t dict = std::min<size_t>(begin, 32768);
            deflateSetDictionary(&z, data + begin - dict, uInt(dict));
        }
        Band& band = out[i];
        const size_t header = with_header && i == 0 ? 2 : 0, trailer = last ? 4 : 0;
        const size_t bound = deflateBound(&z, uLong(end - begin)) + 64;
        band.chunk.resize(8 + header + bound + trailer + 4);
        z.next_in = const_cast<Bytef*>(data + begin);
        z.avail_in = uInt(end - begin);
        z.next_out = band.chunk.data() + 8 + header;
        z.avail_out = uInt(bound);
        const int rc = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
        const size_t produced = bound - z.avail_out;
        deflateEnd(&z);
        if ((last && rc != Z_STREAM_END) || (!last && rc != Z_OK) || z.avail_in != 0) throw Error("zlib: deflate failed");
        band.adler = adler32_z(1, data + begin, end - begin);
        band.length = end - begin;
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

template <class T>
std::vector<std::uint8_t> encode_png_impl(const Image<T>& image, const ImageText& text, const PngOptions& options) {
    if (image.width <= 0 || image.height <= 0 || image.empty()) throw Error("cannot encode an empty image as PNG");
    if (image.channels < 1 || image.channels > 4) throw Error("PNG holds 1-4 channels, not " + std::to_string(image.channels));
    check_text(text);
    constexpr int kBytes = int(sizeof(T));
    const size_t w = size_t(image.width), h = size_t(image.height), bpp = size_t(image.channels) * kBytes, rowbytes = w * bpp;
    // The raw rows, big-endian for 16 bits.
    std::vector<std::uint8_t> swapped;
    const std::uint8_t* raw = reinterpret_cast<const std::uint8_t*>(image.pixels.data());
    if constexpr (kBytes == 2) {
        swapped.resize(rowbytes * h);
        tbb::parallel_for(size_t(0), h, [&](size_t y) {
            const std::uint16_t* src = image.pixels.data() + y * w * size_t(image.channels);
            std::uint8_t* dst = swapped.data() + y * rowbytes;
            for (size_t i = 0; i < w * size_t(image.channels); ++i) {
                dst[2 * i] = std::uint8_t(src[i] >> 8);
                dst[2 * i + 1] = std::uint8_t(src[i]);
            }
        });
        raw = swapped.data();
    }
    std::vector<std::uint8_t> filtered(h * (rowbytes + 1));
    const std::vector<std::uint8_t> zero_row(rowbytes, 0);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, h, 16), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t y = r.begin(); y < r.end(); ++y)
            filter_row(raw + y * rowbytes, y ? raw + (y - 1) * rowbytes : zero_row.data(), rowbytes, bpp, options.filter,
                       &filtered[y * (rowbytes + 1)]);
    });
    const std::vector<Band> bands = deflate_bands(filtered.data(), filtered.size(), options, true);
    std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::uint8_t ihdr[13];
    static const std::uint8_t kColorType[5] = {0, 0, 4, 2, 6};
    put_be32(ihdr, std::uint32_t(w));
    put_be32(ihdr + 4, std::uint32_t(h));
    ihdr[8] = std::uint8_t(8 * kBytes);
    ihdr[9] = kColorType[image.channels];
    ihdr[10] = ihdr[11] = ihdr[12] = 0;  // deflate, adaptive filtering, no interlace
    append_chunk(png, "IHDR", ihdr, sizeof ihdr);
    for (const auto& [key, value] : text) {
        std::vector<std::uint8_t> data(key.begin(), key.end());
        data.push_back(0);
        data.insert(data.end(), value.begin(), value.end());
        append_chunk(png, "tEXt", data.data(), data.size());
    }
    size_t total = png.size() + 12;
    for (const Band& b : bands) total += b.chunk.size();
    png.reserve(total);
    for (const Band& b : bands) png.insert(png.end(), b.chunk.begin(), b.chunk.end());
    append_chunk(png, "IEND", nullptr, 0);
    return png;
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
    return encode_png_impl(image, text, options);
}
std::vector<std::uint8_t> encode_png(const Image16& image, const ImageText& text, const PngOptions& options) {
    return encode_png_impl(image, text, options);
}

void save_png(const std::string& path, const Image8& image, const ImageText& text, const PngOptions& options) {
    if (image.empty()) throw file_error(path, "cannot save an empty image");
    std::vector<std::uint8_t> bytes;
    try {
        bytes = encode_png(image, text, options);
    } catch (const Error& e) {
        throw file_error(path, e.what());
    }
    write_bytes_atomically(path, bytes);
}

void save_png16(const std::string& path, const Image16& image, const ImageText& text, const PngOptions& options) {
    if (image.empty()) throw file_error(path, "cannot save an empty image");
    std::vector<std::uint8_t> bytes;
    try {
        bytes = encode_png(image, text, options);
    } catch (const Error& e) {
        throw file_error(path, e.what());
    }
    write_bytes_atomically(path, bytes);
}

}  // namespace relief::maps
