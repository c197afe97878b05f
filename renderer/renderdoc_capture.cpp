// SPDX-License-Identifier: MIT
#include "renderer/renderdoc_capture.h"

#include "core/error.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <system_error>
#include <vector>

#if __has_include(<renderdoc_app.h>)
#include <renderdoc_app.h>  // librenderdoc-dev: the in-app API's types only; the library is dlopen'd
#define RELIEF_HAS_RENDERDOC_APP 1
namespace {
RENDERDOC_API_1_4_1* api(void* p) { return static_cast<RENDERDOC_API_1_4_1*>(p); }
}  // namespace
#endif

namespace relief::renderer {

#if RELIEF_HAS_RENDERDOC_APP
RenderDocCapture::RenderDocCapture() {
    void* lib = dlopen("librenderdoc.so", RTLD_NOW | RTLD_NOLOAD);
    if (!lib) lib = dlopen("librenderdoc.so", RTLD_NOW);
    if (!lib) {
        reason_ = "RenderDoc is not installed (librenderdoc.so: " + std::string(dlerror()) + "; Debian: librenderdoc)";
        return;
    }
    auto get_api = reinterpret_cast<pRENDERDOC_GetAPI>(dlsym(lib, "RENDERDOC_GetAPI"));
    void* table = nullptr;
    if (!get_api || !get_api(eRENDERDOC_API_Version_1_4_1, &table) || !table) {
        reason_ = "librenderdoc.so has no in-app API 1.4.1";
        return;
    }
    api_ = table;
    template_ = (std::filesystem::temp_directory_path() / ("relief_capture_" + std::to_string(::getpid()))).string();
    api(api_)->SetCaptureFilePathTemplate(template_.c_str());
}

void RenderDocCapture::start() {
    if (!api_) return;
    api(api_)->StartFrameCapture(nullptr, nullptr);
    capturing_ = true;
}

void RenderDocCapture::end(const std::string& path) {
    if (!api_) throw Error(path + ": no capture: " + reason_);
    const std::uint32_t before = api(api_)->GetNumCaptures();
    const std::uint32_t ok = capturing_ ? api(api_)->EndFrameCapture(nullptr, nullptr) : 0;
    capturing_ = false;
    const std::uint32_t count = api(api_)->GetNumCaptures();
    if (!ok || count == 0 || count == before)
        throw Error(path + ": RenderDoc wrote no capture (it did not hook this GL context)");
    std::uint32_t length = 0;
    api(api_)->GetCapture(count - 1, nullptr, &length, nullptr);
    std::vector<char> name(length + 1, '\0');
    api(api_)->GetCapture(count - 1, name.data(), &length, nullptr);
    std::error_code ec;
    std::filesystem::rename(name.data(), path, ec);
    if (ec) {  // another file system: copy, then remove
        std::filesystem::copy_file(name.data(), path, std::filesystem::copy_options::overwrite_existing, ec);
        if (ec) throw Error(path + ": cannot write the capture: " + ec.message());
        std::filesystem::remove(name.data(), ec);
    }
}
#else
RenderDocCapture::RenderDocCapture() : reason_("Relief was built without renderdoc_app.h (Debian: librenderdoc-dev)") {}
void RenderDocCapture::start() {}
void RenderDocCapture::end(const std::string& path) { throw Error(path + ": no capture: " + reason_); }
#endif

}  // namespace relief::renderer
