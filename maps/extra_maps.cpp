// SPDX-License-Identifier: MIT
#include "maps/extra_maps.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace relief::maps {

namespace {
float h0(const ImageF& img, int x, int y) { return img.pixels[img.index(x, y)]; }
}  // namespace

ImageF ambient_occlusion(const ImageF& height, const AmbientOcclusionOptions& o, const ProgressFn& progress) {
    if (height.empty()) throw Error("ao: the input image is empty");
    check_value(ao_radius_param(), o.radius, "ao: ");
    if (o.directions < 1 || o.directions > 64) throw Error("ao: directions is out of range [1, 64]");
    const int w = height.width, h = height.height;
    ImageF out(w, h, 1);
    std::vector<float> dx(size_t(o.directions)), dy(size_t(o.directions));
    for (int d = 0; d < o.directions; ++d) {
        const float a = 2.0f * std::numbers::pi_v<float> * float(d) / float(o.directions);
        dx[size_t(d)] = std::cos(a);
        dy[size_t(d)] = std::sin(a);
    }
    for_rows(h, progress, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < w; ++x) {
                const float hp = h0(height, x, y) * o.depth;
                float occlusion = 0;
                for (int d = 0; d < o.directions; ++d) {
                    float best = 0;  // tangent of the horizon angle
                    for (int s = 1; s <= o.radius; ++s) {
                        const int qx = edge_index(x + int(std::lround(dx[size_t(d)] * float(s))), w, o.edge);
                        const int qy = edge_index(y + int(std::lround(dy[size_t(d)] * float(s))), h, o.edge);
                        best = std::max(best, (h0(height, qx, qy) * o.depth - hp) / float(s));
                    }
                    occlusion += best / std::sqrt(1.0f + best * best);
                }
                out.at(x, y) = 1.0f - occlusion / float(o.directions);
            }
    });
    return out;
}

ImageF cone_map(const ImageF& height, int radius, const ProgressFn& progress) {
    if (height.empty()) throw Error("cone: the input image is empty");
    check_value(cone_radius_param(), radius, "cone: ");
    ConeMapOptions o;
    o.radius = radius;
    o.wrap = false;
    const ImageF ratios = cone_ratio_map(height, o, progress);
    ImageF out(height.width, height.height, 2);
    for (int y = 0; y < height.height; ++y)
        for (int x = 0; x < height.width; ++x) {
            out.at(x, y, 0) = h0(height, x, y);
            out.at(x, y, 1) = ratios.at(x, y);
        }
    return out;
}

ImageF cone_ratio_map(const ImageF& height, const ConeMapOptions& o, const ProgressFn& progress) {
    if (height.empty()) throw Error("cone: the input image is empty");
    if (o.radius < 1 || o.radius > 512) throw Error("cone: radius is out of range [1, 512]");
    if (o.directions < 4 || o.directions > 256) throw Error("cone: directions is out of range [4, 256]");
    const int w = height.width, h = height.height, r = o.radius;
    const float texel = 1.0f / float(w);
    // The heights padded by the radius on every side (wrapped copies, or -1 = "no texel" when clamped), so the
    // searches index without bounds checks or modulo.
    const int pw = w + 2 * r, ph = h + 2 * r;
    std::vector<float> pad(size_t(pw) * size_t(ph));
    float highest = 0.0f;
    for (int y = 0; y < ph; ++y)
        for (int x = 0; x < pw; ++x) {
            const int sx = x - r, sy = y - r;
            float v = -1.0f;
            if (o.wrap) v = h0(height, ((sx % w) + w) % w, ((sy % h) + h) % h);
            else if (sx >= 0 && sy >= 0 && sx < w && sy < h) v = h0(height, sx, sy);
            pad[size_t(y) * size_t(pw) + size_t(x)] = v;
            highest = std::max(highest, v);
        }
    const auto at = [&](int x, int y) { return pad[size_t(y + r) * size_t(pw) + size_t(x + r)]; };
    std::vector<int> step_x(size_t(o.directions) * size_t(r + 1)), step_y(step_x.size());
    for (int k = 0; k < o.directions; ++k) {
        const float a = 2.0f * std::numbers::pi_v<float> * float(k) / float(o.directions);
        for (int i = 0; i <= r; ++i) {
            step_x[size_t(k) * size_t(r + 1) + size_t(i)] = int(std::lround(std::cos(a) * float(i)));
            step_y[size_t(k) * size_t(r + 1) + size_t(i)] = int(std::lround(std::sin(a) * float(i)));
        }
    }
    ImageF out(w, h, 1);
    for_rows(h, progress, [&](int y0, int y1) {
        std::vector<float> profile(size_t(r) + 1);  // relaxed: depths (1 - h) along one direction
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < w; ++x) {
                const float hp = h0(height, x, y);
                // Anything outside the radius is at least radius texels away and rises at most 1 - hp.
                float ratio = hp < 1.0f ? float(r) * texel / (1.0f - hp) : 1.0f;
                ratio = std::min(ratio, 1.0f);
                if (!o.relaxed) {
                    // Square rings outwards; a ring k texels out cannot narrow the cone below k / (highest - hp).
                    for (int k = 1; k <= r; ++k) {
                        if (highest <= hp || float(k) * texel >= ratio * (highest - hp)) break;
                        for (int qy = -k; qy <= k; ++qy) {
                            const int stride = (qy == -k || qy == k) ? 1 : 2 * k;
                            for (int qx = -k; qx <= k; qx += stride) {
                                const float rise = at(x + qx, y + qy) - hp;
                                if (rise <= 0) continue;
                                ratio = std::min(ratio, std::sqrt(float(qx * qx + qy * qy)) * texel / rise);
                            }
                        }
                    }
                } else {
                    // Depth convention here: 0 = the top of the layer, 1 - h = the surface. The ray from the top
                    // above this texel through the top of texel t (depth p[t] < p[0]) runs at depth p[t] * i / t;
                    // past t it stays in the relief while the surface is above it; its first exit bounds the cone.
                    const float d0 = 1.0f - hp;
                    for (int k = 0; k < o.directions; ++k) {
                        const int* sx = &step_x[size_t(k) * size_t(r + 1)];
                        const int* sy = &step_y[size_t(k) * size_t(r + 1)];
                        int n = 0;
                        for (int i = 0; i <= r; ++i, ++n) {
                            const float v = at(x + sx[i], y + sy[i]);
                            if (v < 0.0f) break;  // clamped edge
                            profile[size_t(i)] = 1.0f - v;
                        }
                        for (int t = 1; t < n; ++t) {
                            if (float(t + 1) * texel >= ratio * d0) break;  // exits past t cannot narrow the cone
                            const float dt = profile[size_t(t)];
                            if (dt >= d0) continue;  // not above this texel's top: its ray passes below the apex
                            int e = t + 1;
                            while (e < n && profile[size_t(e)] <= dt * float(e) / float(t)) ++e;  // still in the relief
                            if (e >= n) continue;  // exits beyond the radius: the bound above covers it
                            const float ze = dt * float(e) / float(t);
                            if (ze >= d0) continue;
                            ratio = std::min(ratio, float(e) * texel / (d0 - ze));
                        }
                    }
                }
                out.at(x, y) = std::min(ratio, 1.0f);
            }
    });
    return out;
}

ImageF curvature_map(const ImageF& height, const CurvatureOptions& o, const ProgressFn& progress) {
    if (height.empty()) throw Error("curvature: the input image is empty");
    if (!(o.depth >= 0.0f) || !(o.radius > 0.0f)) throw Error("curvature: depth must be >= 0 and radius > 0");
    const int w = height.width, h = height.height;
    ImageF out(w, h, 1);
    for_rows(h, progress, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
            const int ym = edge_index(y - 1, h, o.edge), yp = edge_index(y + 1, h, o.edge);
            for (int x = 0; x < w; ++x) {
                const int xm = edge_index(x - 1, w, o.edge), xp = edge_index(x + 1, w, o.edge);
                const double c = h0(height, x, y);
                // Central differences in texel units (a clamped border repeats the edge: one-sided there).
                const double zx = o.depth * (h0(height, xp, y) - h0(height, xm, y)) / 2.0;
                const double zy = o.depth * (h0(height, x, yp) - h0(height, x, ym)) / 2.0;
                const double zxx = o.depth * (h0(height, xp, y) - 2.0 * c + h0(height, xm, y));
                const double zyy = o.depth * (h0(height, x, yp) - 2.0 * c + h0(height, x, ym));
                const double zxy =
                    o.depth * (h0(height, xp, yp) - h0(height, xm, yp) - h0(height, xp, ym) + h0(height, xm, ym)) / 4.0;
                const double g = 1.0 + zx * zx + zy * zy;
                const double mean =
                    ((1.0 + zy * zy) * zxx - 2.0 * zx * zy * zxy + (1.0 + zx * zx) * zyy) / (2.0 * g * std::sqrt(g));
                out.at(x, y) = float(0.5 + 0.5 * std::clamp(-mean * double(o.radius), -1.0, 1.0));
            }
        }
    });
    return out;
}

ImageF cavity_map(const ImageF& height, const CavityOptions& o, const ProgressFn& progress) {
    if (height.empty()) throw Error("cavity: the input image is empty");
    if (o.radius < 1 || o.radius > 256) throw Error("cavity: radius is out of range [1, 256]");
    if (!(o.range > 0.0f)) throw Error("cavity: range must be > 0");
    const int w = height.width, h = height.height, r = o.radius;
    // The window mean as two box passes (rows, then columns), summed in double: exact for planes.
    std::vector<double> rows(size_t(w) * size_t(h));
    for_rows(h, sub_progress(progress, 0.0f, 0.5f), [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < w; ++x) {
                double sum = 0.0;
                for (int k = -r; k <= r; ++k) sum += h0(height, edge_index(x + k, w, o.edge), y);
                rows[size_t(y) * size_t(w) + size_t(x)] = sum;
            }
    });
    const double window = double(2 * r + 1) * double(2 * r + 1);
    ImageF out(w, h, 1);
    for_rows(h, sub_progress(progress, 0.5f, 1.0f), [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < w; ++x) {
                double sum = 0.0;
                for (int k = -r; k <= r; ++k) sum += rows[size_t(edge_index(y + k, h, o.edge)) * size_t(w) + size_t(x)];
                const double d = double(o.depth) * (sum / window - double(h0(height, x, y)));
                out.at(x, y) = float(1.0 - std::clamp(d / double(o.range), 0.0, 1.0));
            }
    });
    return out;
}

ImageF pack_height_in_alpha(const ImageF& normals, const ImageF& height) {
    if (normals.width != height.width || normals.height != height.height) throw Error("alpha: the normal and height maps differ in size");
    ImageF out(normals.width, normals.height, 4);
    for (int y = 0; y < normals.height; ++y)
        for (int x = 0; x < normals.width; ++x) {
            for (int c = 0; c < 3; ++c) out.at(x, y, c) = normals.at(x, y, c);
            out.at(x, y, 3) = height.at(x, y, 0);
        }
    return out;
}

ImageF quantize_height(const ImageF& height, int bits) {
    if (bits < 1 || bits > 32) throw Error("quantize: bits is out of range [1, 32]");
    const double levels = std::ldexp(1.0, bits) - 1.0;
    ImageF out = height;
    for (float& v : out.pixels) v = float(std::round(std::clamp(double(v), 0.0, 1.0) * levels) / levels);
    return out;
}

Image8 pack_height_bytes(const ImageF& height, int bits) {
    if (bits != 8 && bits != 16 && bits != 24 && bits != 32) throw Error("pack: bits must be 8, 16, 24 or 32");
    const int bytes = bits / 8;
    const double levels = std::ldexp(1.0, bits) - 1.0;
    Image8 out(height.width, height.height, bytes);
    const size_t n = size_t(height.width) * size_t(height.height);
    for (size_t i = 0; i < n; ++i) {
        const auto code = std::uint64_t(std::llround(std::clamp(double(height.pixels[i * size_t(height.channels)]), 0.0, 1.0) * levels));
        for (int b = 0; b < bytes; ++b) out.pixels[i * size_t(bytes) + size_t(b)] = std::uint8_t(code >> (8 * (bytes - 1 - b)));
    }
    return out;
}

ImageF unpack_height_bytes(const Image8& packed) {
    const int bytes = packed.channels;
    const double levels = std::ldexp(1.0, 8 * bytes) - 1.0;
    ImageF out(packed.width, packed.height, 1);
    const size_t n = size_t(packed.width) * size_t(packed.height);
    for (size_t i = 0; i < n; ++i) {
        std::uint64_t code = 0;
        for (int b = 0; b < bytes; ++b) code = (code << 8) | packed.pixels[i * size_t(bytes) + size_t(b)];
        out.pixels[i] = float(double(code) / levels);
    }
    return out;
}

MapCheck check_map(const ImageF& img, bool normals_decoded) {
    MapCheck r;
    if (img.empty()) return r;
    const int w = img.width, h = img.height, ch = img.channels;
    if (normals_decoded && ch >= 3) {
        r.is_normal_map = true;
        double sum = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const float* p = &img.pixels[img.index(x, y)];
                const double e = std::abs(std::sqrt(double(p[0]) * p[0] + double(p[1]) * p[1] + double(p[2]) * p[2]) - 1.0);
                sum += e;
                r.normal_length_error_max = std::max(r.normal_length_error_max, e);
            }
        r.normal_length_error_mean = sum / (double(w) * h);
    }
    auto diff = [&](int x0, int y0, int x1, int y1) {
        double d = 0;
        for (int c = 0; c < ch; ++c) d += std::abs(double(img.at(x0, y0, c)) - img.at(x1, y1, c));
        return d / ch;
    };
    if (w > 1) {
        double seam = 0, inner = 0;
        for (int y = 0; y < h; ++y) {
            seam += diff(w - 1, y, 0, y);
            for (int x = 0; x + 1 < w; ++x) inner += diff(x, y, x + 1, y);
        }
        r.seam_error_x = seam / h;
        r.interior_step_x = inner / (double(h) * (w - 1));
    }
    if (h > 1) {
        double seam = 0, inner = 0;
        for (int x = 0; x < w; ++x) {
            seam += diff(x, h - 1, x, 0);
            for (int y = 0; y + 1 < h; ++y) inner += diff(x, y, x, y + 1);
        }
        r.seam_error_y = seam / w;
        r.interior_step_y = inner / (double(w) * (h - 1));
    }
    std::vector<int> histogram(256, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float v = img.at(x, y, 0);
            if (normals_decoded && ch >= 3) v = v * 0.5f + 0.5f;
            ++histogram[size_t(std::clamp(std::lround(v * 255.0f), 0L, 255L))];
        }
    int lo = 0, hi = 255;
    while (lo < 255 && histogram[size_t(lo)] == 0) ++lo;
    while (hi > 0 && histogram[size_t(hi)] == 0) --hi;
    int gap = 0;
    for (int i = lo; i <= hi; ++i) {
        if (histogram[size_t(i)] > 0) {
            ++r.levels_used;
            gap = 0;
        } else {
            ++r.histogram_gaps;
            r.largest_gap = std::max(r.largest_gap, ++gap);
        }
    }
    return r;
}

std::string describe(const MapCheck& c) {
    char buf[512];
    std::string s;
    if (c.is_normal_map) {
        std::snprintf(buf, sizeof buf, "normal length error: mean %.5f, max %.5f\n", c.normal_length_error_mean, c.normal_length_error_max);
        s += buf;
    }
    auto ratio = [](double seam, double inner) { return inner > 0 ? seam / inner : (seam > 0 ? INFINITY : 1.0); };
    std::snprintf(buf, sizeof buf, "tiling seam: x %.5f (%.2fx the interior step), y %.5f (%.2fx)\n", c.seam_error_x,
                  ratio(c.seam_error_x, c.interior_step_x), c.seam_error_y, ratio(c.seam_error_y, c.interior_step_y));
    s += buf;
    std::snprintf(buf, sizeof buf, "histogram (channel 0, 8-bit): %d levels used, %d empty levels inside the range, largest gap %d\n",
                  c.levels_used, c.histogram_gaps, c.largest_gap);
    s += buf;
    return s;
}

}  // namespace relief::maps
