// SPDX-License-Identifier: MIT
#pragma once
// Image files, each format through the library made for it: PNG through libpng (reading) and Relief's
// own filtered, band-parallel zlib writer; JPEG through libjpeg-turbo; TIFF through libtiff; OpenEXR through
// OpenEXR; Radiance .hdr through a bounded decoder of our own; TGA/BMP/PSD/GIF/PNM through a private,
// statically linked stb_image (no other stb in the process can be picked up instead).
// Loading never trusts the file: a missing, empty, non-regular, truncated or oversized file throws
// relief::Error naming it. Saving is atomic (temporary file, then rename).
#include "maps/image.h"

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace relief::maps {

/// Largest accepted width or height; bigger files are rejected before decoding.
inline constexpr int kMaxImageDimension = 16384;

/// Text metadata (keyword, text), e.g. {"Relief.NormalConvention", "directx (-Y green)"}: PNG tEXt chunks,
/// EXR string attributes, TIFF ImageDescription lines "keyword=text".
using ImageText = std::vector<std::pair<std::string, std::string>>;
using PngText = ImageText;

/// The value of `key` in `text`, or "" when absent.
std::string find_text(const ImageText& text, const std::string& key);

struct LoadedImage {
    ImageF image;       ///< samples in [0,1] as stored in the file (no transfer function applied); float files as stored
    int bits_per_sample = 8;  ///< 8 or 16 for integer codes; 32 for float samples (EXR half or float, float TIFF, .hdr)
    bool float_samples = false;  ///< EXR, float TIFF, .hdr: samples are values, not codes
    /// SRTM .hgt only: the elevations (metres) that samples 0 and 1 stand for (voids take the lowest).
    double elevation_min = 0, elevation_max = 0;
    ImageText text;      ///< the file's text metadata (PNG tEXt/zTXt/iTXt, EXR string attributes, TIFF description)
    std::string format;  ///< "png", "jpeg", "tiff", "exr", "hdr", "hgt", "tga", ...
};

/// Loads PNG (1-16 bits; libpng), JPEG (libjpeg-turbo), TIFF (8/16-bit, 32-bit float; libtiff), OpenEXR
/// (float/half; R,G,B,A or Y or the first channels), Radiance .hdr (RGBE, flat or RLE), TGA, BMP, PSD, GIF,
/// PNM (stb), SRTM .hgt elevation tiles (big-endian int16, square, any side, e.g. 1201 or 3601; stretched
/// to [0,1]). The format is found from the file's signature (.hgt by name). `color_space` tags the result
/// (the caller knows whether the file is a photo or a data map). Float samples are checked: NaN or Inf is
/// an error naming the file and texel.
LoadedImage load_image(const std::string& path, ColorSpace color_space = ColorSpace::Linear);

/// PNG row filters. Adaptive picks, per row, the filter whose output has the smallest sum of absolute
/// values (libpng's heuristic), which suits both photos and smooth data maps.
enum class PngFilter { Adaptive, None, Sub, Up, Average, Paeth };

/// How deflate looks for redundancy. Filtered photos and noisy maps compress best with Huffman coding alone
/// (LZ77 matches cost more than they save there, and it is several times faster); smooth and flat maps need
/// LZ77. Auto compresses three small samples each way and keeps the smallest (LZ77 only when it wins by 3 %).
enum class PngStrategy { Auto, Default, Rle, HuffmanOnly };

struct PngOptions {
    int compression = 6;  ///< zlib level 0-9 for the LZ77 strategy (0 = stored, no compression)
    PngFilter filter = PngFilter::Adaptive;
    PngStrategy strategy = PngStrategy::Auto;
    /// Images over this many filtered bytes are compressed in bands on all cores (each band primed with the
    /// previous 32 KiB, so the size grows by well under 1 %); 0 = always one band.
    std::size_t parallel_above = std::size_t(1) << 20;
};

/// Encodes a PNG in memory (8 or 16 bits per sample from the image type; 1-4 channels).
std::vector<std::uint8_t> encode_png(const Image8& image, const ImageText& text = {}, const PngOptions& options = {});
std::vector<std::uint8_t> encode_png(const Image16& image, const ImageText& text = {}, const PngOptions& options = {});

/// Saves an 8-bit PNG atomically.
void save_png(const std::string& path, const Image8& image, const ImageText& text = {}, const PngOptions& options = {});
/// Saves a 16-bit PNG atomically.
void save_png16(const std::string& path, const Image16& image, const ImageText& text = {}, const PngOptions& options = {});

/// Saves a PNG whose rows are made on demand: row(y, dst) fills row y with width*channels samples (uint8 or
/// native uint16 for bits = 16). Rows are encoded, filtered and compressed band by band on all cores, so
/// no whole-image copy is made (save_map encodes normal maps this way). row() must be thread-safe.
void save_png_rows(const std::string& path, int width, int height, int channels, int bits,
                   const std::function<void(int y, void* row)>& row, const ImageText& text = {}, const PngOptions& options = {});

/// Saves a TIFF atomically (Deflate with the horizontal / floating-point predictor; 1-4 channels; the text
/// goes into ImageDescription as "keyword=text" lines).
void save_tiff(const std::string& path, const Image8& image, const ImageText& text = {});
void save_tiff(const std::string& path, const Image16& image, const ImageText& text = {});
void save_tiff(const std::string& path, const ImageF& image, const ImageText& text = {});  ///< 32-bit float

/// Float sample type of EXR files.
enum class ExrSamples { Half, Float };
/// Saves an OpenEXR (channels Y, YA, RGB or RGBA; ZIP compression) atomically; `text` becomes string
/// attributes of the header. Half stores samples rounded to 16-bit floats (11 significant bits).
void save_exr(const std::string& path, const ImageF& image, const ImageText& text = {}, ExrSamples samples = ExrSamples::Float);

}  // namespace relief::maps
