// imaging::write_png_fast: uncompressed PNGs that any decoder reads back exactly.
#include "imaging/png_writer.h"
#include "imaging/rgb555.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

struct temp_dir {
    fs::path path;
    temp_dir() {
        path = fs::temp_directory_path() / ("hvp_png_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~temp_dir() { fs::remove_all(path); }
};

cv::Mat noise(int w, int h, int type, int seed) {
    cv::Mat m(h, w, type);
    cv::RNG rng(seed);
    rng.fill(m, cv::RNG::UNIFORM, 0, 256);
    return m;
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
    if (a.size() != b.size() || a.type() != b.type()) return false;
    cv::Mat diff;
    cv::absdiff(a, b, diff);
    return cv::countNonZero(diff.reshape(1)) == 0;
}

}  // namespace

TEST(png_writer, vga_bgr_frame_reads_back_exactly) {
    temp_dir d;
    const cv::Mat bgr = noise(640, 480, CV_8UC3, 1);
    const std::string file = (d.path / "f.png").string();
    imaging::write_png_fast(file, bgr);
    const cv::Mat back = cv::imread(file, cv::IMREAD_UNCHANGED);
    EXPECT_TRUE(identical(back, bgr));
    // 8 signature + 25 IHDR + 12 + (2 + 480 x 1921 + 15 block headers x 5 + 4) IDAT + 12 IEND.
    EXPECT_EQ(fs::file_size(file), 922218u);
}

TEST(png_writer, grey_and_bgra_and_tiny_pictures_read_back_exactly) {
    temp_dir d;
    const cv::Mat pictures[] = {noise(33, 17, CV_8UC1, 2), noise(40, 30, CV_8UC4, 3), noise(1, 1, CV_8UC3, 4),
                                noise(3, 2, CV_8UC3, 5)};
    int i = 0;
    for (const cv::Mat& p : pictures) {
        const std::string file = (d.path / ("p" + std::to_string(i++) + ".png")).string();
        imaging::write_png_fast(file, p);
        EXPECT_TRUE(identical(cv::imread(file, cv::IMREAD_UNCHANGED), p)) << file;
    }
}

TEST(png_writer, a_picture_not_a_submatrix_copy_is_read_row_by_row) {
    temp_dir d;
    const cv::Mat big = noise(100, 80, CV_8UC3, 6);
    const cv::Mat roi = big(cv::Rect(7, 5, 50, 40));  // rows are not contiguous
    const std::string file = (d.path / "roi.png").string();
    imaging::write_png_fast(file, roi);
    EXPECT_TRUE(identical(cv::imread(file, cv::IMREAD_UNCHANGED), roi.clone()));
}

TEST(png_writer, an_unwritable_path_is_an_image_error_naming_it) {
    const std::string file = "/nonexistent-hvp-dir/frame.png";
    try {
        imaging::write_png_fast(file, noise(4, 4, CV_8UC3, 7));
        FAIL() << "no error";
    } catch (const imaging::image_error& e) {
        EXPECT_EQ(std::string(e.what()), file + ": cannot be written (No such file or directory)");
    }
}

TEST(png_writer, pictures_it_cannot_encode_are_refused) {
    EXPECT_THROW(imaging::encode_png_stored(cv::Mat()), imaging::image_error);
    EXPECT_THROW(imaging::encode_png_stored(cv::Mat(4, 4, CV_16UC3, cv::Scalar(1, 2, 3))), imaging::image_error);
    EXPECT_THROW(imaging::encode_png_stored(cv::Mat(4, 4, CV_8UC2, cv::Scalar(1, 2))), imaging::image_error);
}
