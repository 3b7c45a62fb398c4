#include "imaging/opencv_io.h"
#include "imaging/rgb555.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>

#ifndef HVP_OPENCV_IO_MODULE
#define HVP_OPENCV_IO_MODULE "libhvp_opencv_io.so"
#endif

namespace imaging {

namespace fs = std::filesystem;

std::string opencv_io_module_path() {
    if (const char* env = std::getenv("HVP_OPENCV_IO"); env && *env) return env;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path beside = exe.parent_path() / fs::path(HVP_OPENCV_IO_MODULE).filename();
        if (fs::exists(beside, ec)) return beside.string();
    }
    return HVP_OPENCV_IO_MODULE;
}

const opencv_io& opencv() {
    static std::once_flag once;
    static const opencv_io* table = nullptr;
    static std::string error;
    std::call_once(once, [] {
        const std::string path = opencv_io_module_path();
        void* h = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!h) {
            const char* why = ::dlerror();
            error = "OpenCV I/O module " + path + " cannot be loaded (" + (why ? why : "unknown reason") + ")";
            return;
        }
        using table_fn = const opencv_io* (*)();
        auto fn = reinterpret_cast<table_fn>(::dlsym(h, "hvp_opencv_io_table"));
        if (!fn) {
            error = "OpenCV I/O module " + path + " has no hvp_opencv_io_table";
            return;
        }
        table = fn();
    });
    if (!table) throw image_error(error);
    return *table;
}

}  // namespace imaging
