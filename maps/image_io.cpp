// SPDX-License-Identifier: MIT
#include "maps/image_io.h"

#include "core/atomic_file.h"
#include "core/input_file.h"
#include "core/error.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <stb_image.h>
#include <stb_image_write.h>
#include <tiffio.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <zlib.h>

namespace relief::maps {

namespace {

void check_dimensions(const std::string& path, long long w, long long h) {
    if (w <= 0 || h <= 0) throw file_error(path, "image has zero size");
    if (w > kMaxImageDimension || h > kMaxImageDimension) {
        throw file_error(path, "image is " + std::to_string(w) + "x" + std::to_string(h) + ", over the limit of " +
                                   std::to_string(kMaxImageDimension) + " per side");
    }
}

void check_finite(const std::string& path, const ImageF& img) {
    for (size_t i = 0; i < img.pixels.size(); ++i) {
        if (!std::isfinite(img.pixels[i])) {
            const size_t texel = i / size_t(img.channels);
            throw file_error(path, std::string(std::isnan(img.pixels[i]) ? "NaN" : "Inf") + " sample at texel (" +
                                       std::to_string(texel % size_t(img.width)) + ", " + std::to_string(texel / size_t(img.width)) + ")");
        }
    }
}

std::string lower_extension(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    return e;
}

// A decoder's reason for a failure, never empty (stb and libtiff sometimes give none).
std::string decoder_reason(const char* reason) {
    return reason && *reason ? std::string(reason) : std::string("corrupt or truncated data; the decoder gave no reason");
}

// libtiff reports through callbacks; this collects the first error so it can be thrown as one line.
int tiff_error_handler(TIFF*, void* user, const char* module, const char* fmt, va_list ap) {
    auto* message = static_cast<std::string*>(user);
    if (message->empty()) {
        char buf[512];
        std::vsnprintf(buf, sizeof buf, fmt, ap);
        *message = (module ? std::string(module) + ": " : std::string()) + buf;
    }
    return 1;
}
int tiff_warning_handler(TIFF*, void*, const char*, const char*, va_list) { return 1; }  // warnings: silent

LoadedImage load_tiff(const std::string& path) {
    std::string message;
    TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
    TIFFOpenOptionsSetErrorHandlerExtR(options, tiff_error_handler, &message);
    TIFFOpenOptionsSetWarningHandlerExtR(options, tiff_warning_handler, nullptr);
    std::unique_ptr<TIFF, void (*)(TIFF*)> tif(TIFFOpenExt(path.c_str(), "r", options), TIFFClose);
    TIFFOpenOptionsFree(options);
    if (!tif) throw file_error(path, "not a readable TIFF (" + decoder_reason(message.c_str()) + ")");
    std::uint32_t w = 0, h = 0;
    std::uint16_t spp = 1, bps = 8, format = SAMPLEFORMAT_UINT, planar = PLANARCONFIG_CONTIG, photometric = PHOTOMETRIC_MINISBLACK;
    TIFFGetField(tif.get(), TIFFTAG_IMAGEWIDTH, &w);
    TIFFGetField(tif.get(), TIFFTAG_IMAGELENGTH, &h);
    TIFFGetFieldDefaulted(tif.get(), TIFFTAG_SAMPLESPERPIXEL, &spp);
    TIFFGetFieldDefaulted(tif.get(), TIFFTAG_BITSPERSAMPLE, &bps);
    TIFFGetFieldDefaulted(tif.get(), TIFFTAG_SAMPLEFORMAT, &format);
    TIFFGetFieldDefaulted(tif.get(), TIFFTAG_PLANARCONFIG, &planar);
    TIFFGetFieldDefaulted(tif.get(), TIFFTAG_PHOTOMETRIC, &photometric);
    check_dimensions(path, w, h);
    LoadedImage out;
    const bool direct = !TIFFIsTiled(tif.get()) && planar == PLANARCONFIG_CONTIG && spp >= 1 && spp <= 4 &&
                        (photometric == PHOTOMETRIC_MINISBLACK || photometric == PHOTOMETRIC_MINISWHITE || photometric == PHOTOMETRIC_RGB) &&
                        ((format == SAMPLEFORMAT_UINT && (bps == 8 || bps == 16)) || (format == SAMPLEFORMAT_IEEEFP && bps == 32));
    if (direct) {
        ImageF img(int(w), int(h), spp);
        std::vector<unsigned char> line(size_t(TIFFScanlineSize(tif.get())));
        const size_t row_samples = size_t(w) * spp;
        if (line.size() < row_samples * (bps / 8)) throw file_error(path, "TIFF scanline is shorter than its width");
        for (std::uint32_t y = 0; y < h; ++y) {
            message.clear();
            if (TIFFReadScanline(tif.get(), line.data(), y) < 0) throw file_error(path, "truncated or corrupt TIFF (" + message + ")");
            float* dst = &img.pixels[size_t(y) * row_samples];
            for (size_t i = 0; i < row_samples; ++i) {
                if (bps == 8) dst[i] = float(line[i]) / 255.0f;
                else if (bps == 16) {
                    std::uint16_t v;
                    std::memcpy(&v, &line[2 * i], 2);
                    dst[i] = float(v) / 65535.0f;
                } else std::memcpy(&dst[i], &line[4 * i], 4);
            }
        }
        if (photometric == PHOTOMETRIC_MINISWHITE && format == SAMPLEFORMAT_UINT)
            for (float& v : img.pixels) v = 1.0f - v;
        out.image = std::move(img);
        out.bits_per_sample = bps;
        if (format == SAMPLEFORMAT_IEEEFP) check_finite(path, out.image);
        return out;
    }
    // Anything else (palette, YCbCr, tiles, planar, odd depths): libtiff's RGBA reader, 8 bits per sample.
    std::vector<std::uint32_t> rgba(size_t(w) * h);
    if (!TIFFReadRGBAImageOriented(tif.get(), w, h, rgba.data(), ORIENTATION_TOPLEFT, 0)) {
        throw file_error(path, "cannot decode TIFF (" + message + ")");
    }
    ImageF img(int(w), int(h), 4);
    for (size_t i = 0; i < rgba.size(); ++i) {
        img.pixels[4 * i + 0] = float(TIFFGetR(rgba[i])) / 255.0f;
        img.pixels[4 * i + 1] = float(TIFFGetG(rgba[i])) / 255.0f;
        img.pixels[4 * i + 2] = float(TIFFGetB(rgba[i])) / 255.0f;
        img.pixels[4 * i + 3] = float(TIFFGetA(rgba[i])) / 255.0f;
    }
    out.image = std::move(img);
    return out;
}

LoadedImage load_exr(const std::string& path) {
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i dw = file.header().dataWindow();
        const long long w = (long long)dw.max.x - dw.min.x + 1, h = (long long)dw.max.y - dw.min.y + 1;
        check_dimensions(path, w, h);
        const Imf::ChannelList& list = file.header().channels();
        std::vector<std::string> names;
        auto has = [&](const char* n) { return list.findChannel(n) != nullptr; };
        if (has("R") && has("G") && has("B")) names = {"R", "G", "B"};
        else if (has("Y")) names = {"Y"};
        if (!names.empty() && has("A")) names.push_back("A");
        if (names.empty())
            for (auto it = list.begin(); it != list.end() && names.size() < 4; ++it) names.push_back(it.name());
        if (names.empty()) throw file_error(path, "EXR file has no channels");
        const int c = int(names.size());
        ImageF img(int(w), int(h), c);
        Imf::FrameBuffer fb;
        const size_t xs = sizeof(float) * size_t(c), ys = xs * size_t(w);
        // OpenEXR addresses the buffer with absolute data-window coordinates: shift the base accordingly.
        char* base = reinterpret_cast<char*>(img.pixels.data()) - std::ptrdiff_t(dw.min.x) * std::ptrdiff_t(xs) -
                     std::ptrdiff_t(dw.min.y) * std::ptrdiff_t(ys);
        for (int i = 0; i < c; ++i) fb.insert(names[size_t(i)], Imf::Slice(Imf::FLOAT, base + sizeof(float) * size_t(i), xs, ys));
        file.setFrameBuffer(fb);
        file.readPixels(dw.min.y, dw.max.y);
        LoadedImage out;
        out.image = std::move(img);
        out.bits_per_sample = 32;
        check_finite(path, out.image);
        return out;
    } catch (const relief::Error&) {
        throw;
    } catch (const std::exception& e) {
        std::string what = e.what();
        if (const size_t nl = what.find('\n'); nl != std::string::npos) what.resize(nl);
        throw file_error(path, "cannot read OpenEXR (" + what + ")");
    }
}

LoadedImage load_hgt(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw file_error(path, "cannot open");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t samples = bytes.size() / 2;
    const auto side = size_t(std::llround(std::sqrt(double(samples))));
    if (bytes.size() % 2 != 0 || side * side != samples || side < 2) {
        throw file_error(path, "not an SRTM tile: " + std::to_string(bytes.size()) + " bytes is not a square of 16-bit samples");
    }
    check_dimensions(path, (long long)side, (long long)side);
    std::vector<int> v(samples);
    int lo = 32767, hi = -32768;
    for (size_t i = 0; i < samples; ++i) {
        const int s = std::int16_t(std::uint16_t((unsigned char)bytes[2 * i] << 8 | (unsigned char)bytes[2 * i + 1]));
        v[i] = s;
        if (s != -32768) {  // SRTM's void marker
            lo = std::min(lo, s);
            hi = std::max(hi, s);
        }
    }
    if (lo > hi) throw file_error(path, "SRTM tile holds only voids");
    LoadedImage out;
    out.image = ImageF(int(side), int(side), 1);
    const float scale = hi > lo ? 1.0f / float(hi - lo) : 0.0f;
    for (size_t i = 0; i < samples; ++i) out.image.pixels[i] = v[i] == -32768 ? 0.0f : float(v[i] - lo) * scale;
    out.bits_per_sample = 16;
    out.elevation_min = lo;
    out.elevation_max = hi;
    return out;
}

bool starts_with(const std::string& path, const unsigned char* magic, size_t n) {
    std::ifstream in(path, std::ios::binary);
    unsigned char buf[8] = {};
    in.read(reinterpret_cast<char*>(buf), std::streamsize(n));
    return size_t(in.gcount()) == n && std::memcmp(buf, magic, n) == 0;
}

}  // namespace

LoadedImage load_image(const std::string& path, ColorSpace color_space) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw file_error(path, "file not found");
    if (std::filesystem::is_directory(path, ec)) throw file_error(path, "is a directory, not an image");
    check_input_file(path);  // a FIFO or device would block or never end
    if (std::filesystem::file_size(path, ec) == 0) throw file_error(path, "file is empty");
    static constexpr unsigned char kTiffLE[4] = {'I', 'I', 42, 0}, kTiffBE[4] = {'M', 'M', 0, 42}, kExr[4] = {0x76, 0x2f, 0x31, 0x01};
    const std::string ext = lower_extension(path);
    LoadedImage special;
    bool handled = true;
    if (ext == ".hgt") special = load_hgt(path);
    else if (starts_with(path, kTiffLE, 4) || starts_with(path, kTiffBE, 4)) special = load_tiff(path);
    else if (starts_with(path, kExr, 4)) special = load_exr(path);
    else if (ext == ".tif" || ext == ".tiff" || ext == ".exr") throw file_error(path, "not a " + ext.substr(1) + " file (bad signature)");
    else handled = false;
    if (handled) {
        special.image.color_space = color_space;
        return special;
    }
    // stb refuses huge PNGs with a vague "unknown image type": read the PNG header's size first, so the
    // error says what is wrong.
    static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (starts_with(path, kPng, 8)) {
        std::ifstream in(path, std::ios::binary);
        unsigned char head[24] = {};
        in.read(reinterpret_cast<char*>(head), 24);
        if (in.gcount() == 24 && std::memcmp(head + 12, "IHDR", 4) == 0) {
            auto be32 = [](const unsigned char* p) { return (long long)p[0] << 24 | p[1] << 16 | p[2] << 8 | p[3]; };
            check_dimensions(path, be32(head + 16), be32(head + 20));
        }
    }
    int w = 0, h = 0, c = 0;
    if (!stbi_info(path.c_str(), &w, &h, &c)) {
        throw file_error(path, "not a readable image (" + decoder_reason(stbi_failure_reason()) + ")");
    }
    check_dimensions(path, w, h);
    LoadedImage out;
    const bool sixteen = stbi_is_16_bit(path.c_str());
    if (sixteen) {
        std::unique_ptr<stbi_us, void (*)(void*)> data(stbi_load_16(path.c_str(), &w, &h, &c, 0), stbi_image_free);
        if (!data) throw file_error(path, "cannot decode image (" + decoder_reason(stbi_failure_reason()) + ")");
        Image16 img(w, h, c);
        std::copy(data.get(), data.get() + img.pixels.size(), img.pixels.begin());
        out.image = to_float(img);
        out.bits_per_sample = 16;
    } else {
        std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(path.c_str(), &w, &h, &c, 0), stbi_image_free);
        if (!data) throw file_error(path, "cannot decode image (" + decoder_reason(stbi_failure_reason()) + ")");
        Image8 img(w, h, c);
        std::copy(data.get(), data.get() + img.pixels.size(), img.pixels.begin());
        out.image = to_float(img);
        out.bits_per_sample = 8;
    }
    out.image.color_space = color_space;
    return out;
}

namespace {
void append(std::vector<unsigned char>& out, const void* data, size_t n) {
    auto p = static_cast<const unsigned char*>(data);
    out.insert(out.end(), p, p + n);
}
void check_savable(const std::string& path, int w, int h, int c) {
    if (w <= 0 || h <= 0) throw file_error(path, "cannot save an empty image");
    if (c < 1 || c > 4) throw file_error(path, "cannot save an image with " + std::to_string(c) + " channels");
}
void put_be32(std::vector<unsigned char>& v, std::uint32_t x) {
    unsigned char b[4] = {static_cast<unsigned char>(x >> 24), static_cast<unsigned char>(x >> 16),
                          static_cast<unsigned char>(x >> 8), static_cast<unsigned char>(x)};
    append(v, b, 4);
}
void put_chunk(std::vector<unsigned char>& png, const char type[4], const std::vector<unsigned char>& data) {
    put_be32(png, std::uint32_t(data.size()));
    std::vector<unsigned char> body(type, type + 4);
    body.insert(body.end(), data.begin(), data.end());
    append(png, body.data(), body.size());
    put_be32(png, std::uint32_t(crc32(0, body.data(), uInt(body.size()))));
}
// Inserts tEXt chunks before IEND (the last 12 bytes of a PNG).
void add_text_chunks(std::vector<unsigned char>& png, const PngText& text) {
    if (text.empty()) return;
    std::vector<unsigned char> tail(png.end() - 12, png.end());
    png.resize(png.size() - 12);
    for (const auto& [key, value] : text) {
        std::vector<unsigned char> data(key.begin(), key.end());
        data.push_back(0);
        data.insert(data.end(), value.begin(), value.end());
        put_chunk(png, "tEXt", data);
    }
    png.insert(png.end(), tail.begin(), tail.end());
}
}  // namespace

void save_png(const std::string& path, const Image8& image, const PngText& text) {
    check_savable(path, image.width, image.height, image.channels);
    std::vector<unsigned char> bytes;
    auto sink = [](void* ctx, void* data, int size) {
        append(*static_cast<std::vector<unsigned char>*>(ctx), data, size_t(size));
    };
    if (!stbi_write_png_to_func(sink, &bytes, image.width, image.height, image.channels, image.pixels.data(),
                                image.width * image.channels)) {
        throw file_error(path, "PNG encoding failed");
    }
    add_text_chunks(bytes, text);
    write_bytes_atomically(path, bytes);
}

void save_png16(const std::string& path, const Image16& image, const PngText& text) {
    // stb_image_write has no 16-bit PNG, so this writes the few chunks by hand with zlib.
    check_savable(path, image.width, image.height, image.channels);
    static const unsigned char kColorType[5] = {0, 0, 4, 2, 6};
    std::vector<unsigned char> raw;
    raw.reserve(size_t(image.height) * (1 + size_t(image.width) * image.channels * 2));
    for (int y = 0; y < image.height; ++y) {
        raw.push_back(0);  // filter: none
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < image.channels; ++c) {
                const std::uint16_t v = image.at(x, y, c);
                raw.push_back(static_cast<unsigned char>(v >> 8));
                raw.push_back(static_cast<unsigned char>(v & 0xff));
            }
    }
    uLongf zsize = compressBound(uLong(raw.size()));
    std::vector<unsigned char> z(zsize);
    if (compress2(z.data(), &zsize, raw.data(), uLong(raw.size()), 6) != Z_OK) throw file_error(path, "zlib failed");
    z.resize(zsize);
    std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<unsigned char> ihdr;
    put_be32(ihdr, std::uint32_t(image.width));
    put_be32(ihdr, std::uint32_t(image.height));
    ihdr.push_back(16);
    ihdr.push_back(kColorType[image.channels]);
    ihdr.push_back(0);
    ihdr.push_back(0);
    ihdr.push_back(0);
    put_chunk(png, "IHDR", ihdr);
    put_chunk(png, "IDAT", z);
    put_chunk(png, "IEND", {});
    add_text_chunks(png, text);
    write_bytes_atomically(path, png);
}

void save_exr(const std::string& path, const ImageF& image, const PngText& text) {
    check_savable(path, image.width, image.height, image.channels);
    static const char* const kNames[5][4] = {{}, {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
    write_file_atomically(path, [&](const std::string& temp) {
        try {
            Imf::Header header(image.width, image.height);
            header.compression() = Imf::ZIP_COMPRESSION;
            for (const auto& [key, value] : text) header.insert(key, Imf::StringAttribute(value));
            for (int c = 0; c < image.channels; ++c) header.channels().insert(kNames[image.channels][c], Imf::Channel(Imf::FLOAT));
            Imf::OutputFile file(temp.c_str(), header);
            Imf::FrameBuffer fb;
            const size_t xs = sizeof(float) * size_t(image.channels), ys = xs * size_t(image.width);
            char* base = const_cast<char*>(reinterpret_cast<const char*>(image.pixels.data()));
            for (int c = 0; c < image.channels; ++c)
                fb.insert(kNames[image.channels][c], Imf::Slice(Imf::FLOAT, base + sizeof(float) * size_t(c), xs, ys));
            file.setFrameBuffer(fb);
            file.writePixels(image.height);
        } catch (const std::exception& e) {
            throw file_error(path, std::string("cannot write OpenEXR (") + e.what() + ")");
        }
    });
}

}  // namespace relief::maps
