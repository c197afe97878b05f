// SPDX-License-Identifier: MIT
#include "maps/image_io.h"

#include "core/atomic_file.h"
#include "core/error.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <zlib.h>

namespace relief::maps {

LoadedImage load_image(const std::string& path, ColorSpace color_space) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw file_error(path, "file not found");
    if (std::filesystem::is_directory(path, ec)) throw file_error(path, "is a directory, not an image");
    if (std::filesystem::file_size(path, ec) == 0) throw file_error(path, "file is empty");
    int w = 0, h = 0, c = 0;
    if (!stbi_info(path.c_str(), &w, &h, &c)) {
        throw file_error(path, std::string("not a readable image (") + stbi_failure_reason() + ")");
    }
    if (w <= 0 || h <= 0) throw file_error(path, "image has zero size");
    if (w > kMaxImageDimension || h > kMaxImageDimension) {
        throw file_error(path, "image is " + std::to_string(w) + "x" + std::to_string(h) + ", over the limit of " +
                                   std::to_string(kMaxImageDimension) + " per side");
    }
    LoadedImage out;
    const bool sixteen = stbi_is_16_bit(path.c_str());
    if (sixteen) {
        std::unique_ptr<stbi_us, void (*)(void*)> data(stbi_load_16(path.c_str(), &w, &h, &c, 0), stbi_image_free);
        if (!data) throw file_error(path, std::string("cannot decode image (") + stbi_failure_reason() + ")");
        Image16 img(w, h, c);
        std::copy(data.get(), data.get() + img.pixels.size(), img.pixels.begin());
        out.image = to_float(img);
        out.bits_per_sample = 16;
    } else {
        std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(path.c_str(), &w, &h, &c, 0), stbi_image_free);
        if (!data) throw file_error(path, std::string("cannot decode image (") + stbi_failure_reason() + ")");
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
}  // namespace

void save_png(const std::string& path, const Image8& image) {
    check_savable(path, image.width, image.height, image.channels);
    std::vector<unsigned char> bytes;
    auto sink = [](void* ctx, void* data, int size) {
        append(*static_cast<std::vector<unsigned char>*>(ctx), data, size_t(size));
    };
    if (!stbi_write_png_to_func(sink, &bytes, image.width, image.height, image.channels, image.pixels.data(),
                                image.width * image.channels)) {
        throw file_error(path, "PNG encoding failed");
    }
    write_bytes_atomically(path, bytes);
}

void save_png16(const std::string& path, const Image16& image) {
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
    write_bytes_atomically(path, png);
}

}  // namespace relief::maps
