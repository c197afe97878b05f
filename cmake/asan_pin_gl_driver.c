/* SPDX-License-Identifier: MIT */
/* Preloaded by the sanitize test preset (LD_PRELOAD, CMakePresets.json). Mesa's EGL vendor library and its
 * DRI driver leak about 112 bytes of their own state per process and are dlclose()d when the display is
 * terminated, before LeakSanitizer looks at exit: the leak's stack then runs through an "<unknown module>"
 * and tests/sanitizers/lsan.supp, which suppresses driver leaks by module, cannot match it. Keeping both
 * mapped until exit (RTLD_NODELETE) lets LeakSanitizer name the module, so only the driver's leaks are
 * suppressed and Relief's own still fail. It does nothing in processes without ASan (the shells and tools
 * the tests start) and when the libraries are absent. Built without sanitizers. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stddef.h>

__attribute__((constructor)) static void relief_pin_gl_driver(void) {
    if (dlsym(RTLD_DEFAULT, "__asan_init") == NULL) return;
    static const char* const libraries[] = {"libEGL_mesa.so.0", "/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so"};
    for (unsigned i = 0; i < sizeof libraries / sizeof libraries[0]; ++i) dlopen(libraries[i], RTLD_LAZY | RTLD_NODELETE);
}
