#include "input_hashes.h"

#include "build_info.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace hvp::app {
namespace {

std::string hex(uint64_t v) {
    char s[17];
    std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
    return s;
}

// The picture extensions a folder source takes (imaging/src/frame_sources.cpp's is_picture_name).
bool picture_name(const fs::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (const char* x : {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".ppm", ".pgm", ".pnm", ".webp"})
        if (e == x) return true;
    return false;
}

}  // namespace

// The files the spec reads, in the order imaging/frame_sources.cpp reads them.
std::vector<std::string> files_of(const std::string& spec, uint64_t frames) {
    std::vector<std::string> files;
    std::error_code ec;
    if (fs::is_directory(spec, ec)) {
        for (const auto& e : fs::directory_iterator(spec, ec))
            if (e.is_regular_file() && picture_name(e.path())) files.push_back(e.path().string());
        std::sort(files.begin(), files.end());
    } else if (spec.find('%') != std::string::npos) {
        auto numbered = [&](long i) {
            std::vector<char> s(spec.size() + 32);
            std::snprintf(s.data(), s.size(), spec.c_str(), i);
            return std::string(s.data());
        };
        for (long i = fs::exists(numbered(0)) ? 0 : 1; fs::exists(numbered(i)) && files.size() < frames; ++i)
            files.push_back(numbered(i));
    } else {
        files.push_back(spec);
    }
    if (files.size() > frames) files.resize(frames);
    return files;
}

uint64_t fnv1a64_file(const std::string& path, uint64_t h, uint64_t* also) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error(path + ": cannot be read");
    char buf[1 << 16];
    uint64_t a = also ? *also : 0;
    constexpr uint64_t prime = 0x100000001b3ull;
    while (f.read(buf, sizeof buf) || f.gcount() > 0) {
        const std::streamsize n = f.gcount();
        // Both hashes in one pass: the file is read once, and the two multiplications a byte
        // do not wait for each other.
        if (also) {
            for (std::streamsize i = 0; i < n; ++i) {
                const auto c = static_cast<unsigned char>(buf[i]);
                h = (h ^ c) * prime;
                a = (a ^ c) * prime;
            }
        } else {
            for (std::streamsize i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(buf[i])) * prime;
        }
        if (!f) break;
    }
    if (also) *also = a;
    return h;
}

nlohmann::ordered_json describe_input(const std::string& spec, uint64_t frames) {
    nlohmann::ordered_json j;
    j["spec"] = spec;
    if (spec.rfind("scene", 0) == 0 && (spec == "scene" || spec.rfind("scene:", 0) == 0)) {
        j["scene"] = spec == "scene" ? "scene:left" : spec;  // built in: its name is its content
        return j;
    }
    uint64_t all = fnv1a64_basis;
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const auto& file : files_of(spec, frames)) {
        list.push_back({{"path", file}, {"fnv1a64", hex(fnv1a64_file(file, fnv1a64_basis, &all))}});
    }
    j["files"] = list;
    j["fnv1a64"] = hex(all);
    return j;
}

nlohmann::ordered_json provenance(const options& o) {
    nlohmann::ordered_json p;
    p["version"] = config::project_version();
    p["git_revision"] = config::git_revision();
    p["inputs"] = {{"left", describe_input(o.left, o.frames)}, {"right", describe_input(o.right, o.frames)}};
    return p;
}

}  // namespace hvp::app
