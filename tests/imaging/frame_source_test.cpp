// Frame sources: each kind gives the pictures it was made from, knows how many it
// has, and refuses bad input (missing file, unreadable video, empty folder, zero
// frames) and frames past its end with a message that names the problem.
#include "imaging/frame_sources.h"
#include "imaging/read_ahead.h"
#include "imaging/scene_pacing.h"
#include "test_files.h"

#include "imaging/rgb555.h"
#include "imaging/scene.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>

#include <unistd.h>

namespace fs = std::filesystem;
using hvp::frame_source;
using hvp::frame_source_error;

namespace {

// A fresh folder per test, removed afterwards.
struct temp_dir {
    fs::path path;
    temp_dir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path = hvp::testing::scratch_root() /
               ("hvp_frame_source_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~temp_dir() { fs::remove_all(path); }
    std::string operator/(const std::string& f) const { return (path / f).string(); }
};

// Picture i of a test set: a flat colour that differs per picture, plus a mark.
cv::Mat picture(int i, int w = 64, int h = 48) {
    cv::Mat m(h, w, CV_8UC3, cv::Scalar(20 + 40 * i, 200 - 30 * i, 90 + 15 * i));
    m.at<cv::Vec3b>(i % h, i % w) = cv::Vec3b(255, 255, 255);
    return m;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// Expects `f` to throw frame_source_error whose message contains `text`.
template <class F>
void expect_error(F f, const std::string& text) {
    try {
        f();
        ADD_FAILURE() << "no error; expected one containing \"" << text << "\"";
    } catch (const frame_source_error& e) {
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
}

TEST(frame_source, picture_repeats_for_ever_and_limits_to_max_frames) {
    temp_dir d;
    cv::imwrite(d / "a.png", picture(1));
    auto s = hvp::make_picture_source(d / "a.png");
    EXPECT_EQ(s->frame_count(), frame_source::unlimited);
    EXPECT_TRUE(same(s->frame(0), picture(1)));
    EXPECT_TRUE(same(s->frame(123456), picture(1)));
    auto three = hvp::make_picture_source(d / "a.png", 3);
    EXPECT_EQ(three->frame_count(), 3u);
    EXPECT_TRUE(same(three->frame(2), picture(1)));
    expect_error([&] { three->frame(3); }, "frame 3 asked for, but it has only 3");
}

TEST(frame_source, numbered_sequence_from_one_or_zero_stops_at_the_first_gap) {
    temp_dir d;
    for (int i = 1; i <= 3; ++i) cv::imwrite(d / ("img_" + std::to_string(1000 + i).substr(1) + ".png"), picture(i));
    cv::imwrite(d / "img_005.png", picture(5));  // after a gap: not part of the sequence
    auto s = hvp::make_sequence_source(d / "img_%03d.png");
    ASSERT_EQ(s->frame_count(), 3u);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(same(s->frame(i), picture(i + 1))) << i;
    expect_error([&] { s->frame(3); }, "only 3");

    cv::imwrite(d / "img_000.png", picture(0));
    auto z = hvp::make_sequence_source(d / "img_%03d.png");
    ASSERT_EQ(z->frame_count(), 4u);
    EXPECT_TRUE(same(z->frame(0), picture(0)));
}

TEST(frame_source, folder_gives_its_pictures_in_name_order) {
    temp_dir d;
    cv::imwrite(d / "c.png", picture(3));
    cv::imwrite(d / "a.png", picture(1));
    cv::imwrite(d / "b.bmp", picture(2));
    std::ofstream(d / "notes.txt") << "not a picture";
    auto s = hvp::make_folder_source(d.path.string());
    ASSERT_EQ(s->frame_count(), 3u);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(same(s->frame(i), picture(i + 1))) << i;
    EXPECT_EQ(hvp::make_folder_source(d.path.string(), 2)->frame_count(), 2u);
}

TEST(frame_source, video_frames_in_order_and_its_length) {
    temp_dir d;
    const std::string path = d / "clip.avi";
    {
        // MJPEG in AVI: OpenCV's own encoder, present in every build.
        cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(64, 48));
        ASSERT_TRUE(w.isOpened());
        for (int i = 0; i < 5; ++i) w.write(picture(i));
    }
    auto s = hvp::make_video_source(path);
    ASSERT_EQ(s->frame_count(), 5u);
    // MJPEG is lossy: each frame is near its flat colour, and nearer it than any other.
    auto dist = [](const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_L1) / a.total(); };
    for (int i : {0, 1, 2, 4, 3, 0}) {  // also backwards: decoded again from the start
        const cv::Mat f = s->frame(i);
        ASSERT_EQ(f.size(), cv::Size(64, 48));
        EXPECT_LT(dist(f, picture(i)), 12.0) << i;
        for (int j = 0; j < 5; ++j)
            if (j != i) {
                EXPECT_LT(dist(f, picture(i)), dist(f, picture(j))) << i << " vs " << j;
            }
    }
    expect_error([&] { s->frame(5); }, "only 5");
    EXPECT_EQ(hvp::make_video_source(path, 2)->frame_count(), 2u);
}

TEST(frame_source, scene_views_are_the_built_in_textured_stereo_pair) {
    const auto scene = imaging::make_textured_stereo_scene(640, 480);
    auto l = hvp::make_scene_source(hvp::stereo_view::left);
    auto r = hvp::open_frame_source("scene:right");
    EXPECT_EQ(l->frame_count(), frame_source::unlimited);
    EXPECT_TRUE(same(l->frame(0), scene.left.bgr));
    EXPECT_TRUE(same(r->frame(7), scene.right.bgr));
    EXPECT_FALSE(same(l->frame(0), r->frame(0)));
}

// The texture moves with each object by its disparity, and stays below the Harris
// threshold: every known corner is found within a pixel, hardly anything else.
TEST(textured_scene, grain_follows_the_disparity_and_the_corners_stay_known) {
    const auto flat = imaging::make_stereo_scene(640, 480);
    const auto tex = imaging::make_textured_stereo_scene(640, 480);
    ASSERT_EQ(tex.disparity, flat.disparity);
    EXPECT_FALSE(same(tex.left.bgr, flat.left.bgr));
    EXPECT_TRUE(same(imaging::make_scene().bgr, flat.left.bgr));  // the flat scene is unchanged
    // Every object's pixels, seen by the right camera d columns to the left.
    const cv::Rect boxes[] = {
        {60, 60, 120, 100}, {260, 80, 120, 120}, {490, 80, 40, 40}, {90, 280, 140, 140}, {440, 300, 140, 120}};
    for (int i = 0; i < 5; ++i) {
        const cv::Rect inner(boxes[i].x + 2, boxes[i].y + 2, boxes[i].width - 4, boxes[i].height - 4);
        const int d = tex.disparity[i];
        EXPECT_TRUE(same(tex.left.bgr(inner), tex.right.bgr(inner - cv::Point(d, 0)))) << "object " << i;
        EXPECT_FALSE(same(tex.left.bgr(inner), tex.right.bgr(inner))) << "object " << i;
    }
    // Grain of exactly one RGB555 step: c8 >> 3 differs by at most 1 from the flat scene.
    cv::Mat diff;
    cv::absdiff(tex.left.bgr, flat.left.bgr, diff);
    double most = 0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &most);
    EXPECT_EQ(most, 8.0);
    for (const auto* view : {&tex.left, &tex.right}) {
        const auto flat_view = view == &tex.left ? flat.left : flat.right;
        ASSERT_EQ(view->corners.size(), flat_view.corners.size());
        const auto found = harris::detect_corners(imaging::to_rgb555(view->bgr), {}).corners;
        int spurious = 0;
        for (const auto& t : view->corners) {
            bool hit = false;
            for (const auto& f : found) hit |= std::max(std::abs(f.row - t.row), std::abs(f.col - t.col)) <= 1;
            EXPECT_TRUE(hit) << "corner " << t.row << "," << t.col;
        }
        for (const auto& f : found) {
            bool near = false;
            for (const auto& t : view->corners) near |= std::max(std::abs(f.row - t.row), std::abs(f.col - t.col)) <= 1;
            spurious += !near;
        }
        EXPECT_LE(spurious, 2);
    }
}

TEST(frame_source, open_picks_the_kind_from_the_path) {
    temp_dir d;
    cv::imwrite(d / "p_1.png", picture(1));
    cv::imwrite(d / "p_2.png", picture(2));
    EXPECT_EQ(hvp::open_frame_source(d / "p_1.png")->describe(), "picture " + (d / "p_1.png"));
    EXPECT_EQ(hvp::open_frame_source(d / "p_%d.png")->frame_count(), 2u);
    EXPECT_EQ(hvp::open_frame_source(d.path.string())->frame_count(), 2u);
    EXPECT_EQ(hvp::open_frame_source("scene")->describe(), "built-in scene (left view)");
}

TEST(frame_source, missing_files_are_named) {
    temp_dir d;
    expect_error([&] { hvp::make_picture_source(d / "none.png"); }, "none.png: no such file");
    expect_error([&] { hvp::make_video_source(d / "none.avi"); }, "none.avi: no such file");
    expect_error([&] { hvp::open_frame_source(d / "none.mp4"); }, "none.mp4: no such file");
    expect_error([&] { hvp::make_sequence_source(d / "img_%04d.png"); }, "empty sequence");
    expect_error([&] { hvp::make_folder_source(d / "nowhere"); }, "nowhere: no such folder");
}

TEST(frame_source, unreadable_files_are_named) {
    temp_dir d;
    std::ofstream(d / "junk.avi") << "this is not a video at all";
    std::ofstream(d / "junk.png") << "nor a picture";
    expect_error([&] { hvp::make_video_source(d / "junk.avi"); }, "junk.avi: not a video OpenCV can read");
    expect_error([&] { hvp::make_picture_source(d / "junk.png"); }, "junk.png: not a picture");
    // A folder whose first picture file is unreadable fails when made, not mid-run.
    expect_error([&] { hvp::make_folder_source(d.path.string()); }, "junk.png: not a picture");
    expect_error([&] { hvp::make_sequence_source(d / "img.png"); }, "needs exactly one %d");
    expect_error([&] { hvp::make_sequence_source(d / "img_%d_%d.png"); }, "needs exactly one %d");
}

TEST(frame_source, empty_folder_is_refused) {
    temp_dir d;
    std::ofstream(d / "readme.txt") << "no pictures here";
    expect_error([&] { hvp::make_folder_source(d.path.string()); }, "empty folder");
    expect_error([&] { hvp::open_frame_source(d.path.string()); }, "empty folder");
}

TEST(frame_source, zero_frames_requested_is_refused_by_every_kind) {
    temp_dir d;
    cv::imwrite(d / "f_0.png", picture(0));
    {
        cv::VideoWriter w(d / "v.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(64, 48));
        w.write(picture(0));
    }
    expect_error([&] { hvp::make_picture_source(d / "f_0.png", 0); }, "zero frames requested");
    expect_error([&] { hvp::make_sequence_source(d / "f_%d.png", 0); }, "zero frames requested");
    expect_error([&] { hvp::make_folder_source(d.path.string(), 0); }, "zero frames requested");
    expect_error([&] { hvp::make_video_source(d / "v.avi", 0); }, "zero frames requested");
    expect_error([&] { hvp::make_scene_source(hvp::stereo_view::left, 0); }, "zero frames requested");
    expect_error([&] { hvp::make_memory_source({}); }, "zero frames requested");
}

}  // namespace

TEST(frame_source, picture_ids_say_which_frames_are_the_same_picture) {
    temp_dir d;
    cv::imwrite(d / "a.png", picture(1));
    cv::imwrite(d / "b.png", picture(2));
    // A still picture (and the built-in scene) is one picture for every frame.
    auto still = hvp::make_picture_source(d / "a.png");
    EXPECT_EQ(still->picture_id(0), 0u);
    EXPECT_EQ(still->picture_id(123456), 0u);
    EXPECT_EQ(hvp::make_scene_source(hvp::stereo_view::right)->picture_id(9), 0u);
    // Every other kind: frame n is picture n.
    auto folder = hvp::make_folder_source(d.path.string());
    EXPECT_EQ(folder->picture_id(0), 0u);
    EXPECT_EQ(folder->picture_id(1), 1u);
    auto mem = hvp::make_memory_source({picture(1), picture(1), picture(2)});
    EXPECT_EQ(mem->picture_id(2), 2u);
}

TEST(per_capture_source, shows_one_picture_until_it_is_captured) {
    uint64_t captured = 0;
    hvp::per_capture_source s(hvp::make_memory_source({picture(0), picture(1), picture(2)}), [&] { return captured; });
    EXPECT_EQ(s.frame_count(), frame_source::unlimited);
    // Any sensor frame before the first capture is picture 0, with picture 0's id.
    EXPECT_TRUE(same(s.frame(0), picture(0)));
    EXPECT_TRUE(same(s.frame(7), picture(0)));
    EXPECT_EQ(s.picture_id(0), 0u);
    EXPECT_EQ(s.picture_id(7), 0u);
    captured = 1;
    EXPECT_TRUE(same(s.frame(8), picture(1)));
    EXPECT_EQ(s.picture_id(8), 1u);
    captured = 5;  // past the last picture: the last one stays
    EXPECT_TRUE(same(s.frame(9), picture(2)));
    EXPECT_EQ(s.picture_id(9), 2u);
    // Over a still picture: one id whatever was captured.
    temp_dir d;
    cv::imwrite(d / "a.png", picture(3));
    hvp::per_capture_source over_still(hvp::make_picture_source(d / "a.png"), [&] { return captured; });
    EXPECT_EQ(over_still.picture_id(0), 0u);
    captured = 6;
    EXPECT_EQ(over_still.picture_id(1), 0u);
}

namespace {

// A PNG of picture(i) cut short: its header whole, its data not.
void write_cut_png(const std::string& path, int i) {
    cv::imwrite(path, picture(i));
    std::ifstream in(path, std::ios::binary);
    const std::string bytes(std::istreambuf_iterator<char>(in), {});
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
}

// s_0.png .. s_3.png of pictures 0..3, s_2.png cut short.
void write_damaged_sequence(const temp_dir& d) {
    cv::imwrite(d / "s_0.png", picture(0));
    cv::imwrite(d / "s_1.png", picture(1));
    write_cut_png(d / "s_2.png", 2);
    cv::imwrite(d / "s_3.png", picture(3));
}

}  // namespace

TEST(frame_source, check_frames_finds_the_first_damaged_picture_the_run_would_use) {
    temp_dir d;
    write_damaged_sequence(d);
    // Made without complaint: only the first picture is read then.
    const auto seq = hvp::make_sequence_source(d / "s_%d.png");
    ASSERT_EQ(seq->frame_count(), 4u);
    EXPECT_NO_THROW(seq->check_frames(2));  // frames 0 and 1 only
    expect_error([&] { seq->check_frames(3); }, "sequence " + (d / "s_%d.png") + ": frame 2: " + (d / "s_2.png") +
                                                    ": corrupt or truncated PNG (libpng: ");
    expect_error([&] { seq->check_frames(frame_source::unlimited); }, ": frame 2: ");
    // The same in a folder, in name order.
    const auto folder = hvp::make_folder_source(d.path.string());
    EXPECT_NO_THROW(folder->check_frames(2));
    expect_error([&] { folder->check_frames(4); }, "folder " + d.path.string() + ": frame 2: " + (d / "s_2.png"));
    // A source limited to its first frames checks no further.
    EXPECT_NO_THROW(hvp::make_sequence_source(d / "s_%d.png", 2)->check_frames(4));
    EXPECT_NO_THROW(seq->check_frames(0));
    EXPECT_NO_THROW(seq->check_frames(1));
}

// The pictures are checked in two halves at once: of several damaged ones, the
// first is named, whichever half it is in.
TEST(frame_source, check_frames_names_the_first_of_several_damaged_pictures) {
    temp_dir d;
    for (int i = 0; i < 9; ++i) cv::imwrite(d / ("s_" + std::to_string(i) + ".png"), picture(i));
    write_cut_png(d / "s_7.png", 7);
    const auto seq = hvp::make_sequence_source(d / "s_%d.png");
    expect_error([&] { seq->check_frames(9); }, ": frame 7: " + (d / "s_7.png"));  // second half only
    write_cut_png(d / "s_2.png", 2);
    for (uint64_t n : {4u, 8u, 9u}) expect_error([&] { seq->check_frames(n); }, ": frame 2: " + (d / "s_2.png"));
    write_cut_png(d / "s_6.png", 6);  // two in the second half
    cv::imwrite(d / "s_2.png", picture(2));
    expect_error([&] { seq->check_frames(9); }, ": frame 6: " + (d / "s_6.png"));
}

TEST(frame_source, check_frames_has_nothing_more_to_check_for_sources_read_whole) {
    temp_dir d;
    cv::imwrite(d / "p.png", picture(0));
    EXPECT_NO_THROW(hvp::make_picture_source(d / "p.png")->check_frames(100000));
    EXPECT_NO_THROW(hvp::make_scene_source(hvp::stereo_view::left)->check_frames(100000));
    write_cut_png(d / "cut.png", 1);
    expect_error([&] { hvp::make_picture_source(d / "cut.png"); }, (d / "cut.png") + ": corrupt or truncated PNG");
}

// Reading ahead (imaging/read_ahead.h): frame n + 1 is read on a thread of its own
// while frame n is used, and the source gives exactly what the wrapped one gives.
namespace {

// Pictures in memory that note which frames were read, on which thread, and fail
// at one frame if told to.
class recording_source : public frame_source {
public:
    explicit recording_source(unsigned n, uint64_t fail_at = UINT64_MAX) : fail_at_(fail_at) {
        for (unsigned i = 0; i < n; ++i) pictures_.push_back(picture(int(i)));
    }
    uint64_t frame_count() const override { return pictures_.size(); }
    cv::Mat frame(uint64_t n) override {
        check_index(n);
        {
            std::lock_guard<std::mutex> l(m_);
            reads_.push_back(n);
            threads_.push_back(std::this_thread::get_id());
        }
        if (n == fail_at_) throw frame_source_error("recorded pictures: frame " + std::to_string(n) + " is damaged");
        return pictures_[n].clone();
    }
    std::string describe() const override { return "recorded pictures"; }
    std::vector<uint64_t> reads() const {
        std::lock_guard<std::mutex> l(m_);
        return reads_;
    }
    std::vector<std::thread::id> threads() const {
        std::lock_guard<std::mutex> l(m_);
        return threads_;
    }

private:
    std::vector<cv::Mat> pictures_;
    uint64_t fail_at_;
    mutable std::mutex m_;
    std::vector<uint64_t> reads_;
    std::vector<std::thread::id> threads_;
};

std::size_t threads_of_this_process() {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator("/proc/self/task")) n += e.is_directory();
    return n;
}

}  // namespace

TEST(read_ahead_source, reads_the_next_frame_on_its_own_thread_and_nothing_past_the_end) {
    auto inner = std::make_unique<recording_source>(4);
    const recording_source& rec = *inner;
    hvp::read_ahead_source s(std::move(inner));
    EXPECT_EQ(s.frame_count(), 4u);
    EXPECT_EQ(s.describe(), "recorded pictures");
    EXPECT_TRUE(rec.reads().empty());  // nothing read before it is asked for
    for (int i = 0; i < 4; ++i) EXPECT_TRUE(same(s.frame(i), picture(i))) << i;
    // Each frame read once, in order: the first when asked, the others ahead.
    EXPECT_EQ(rec.reads(), (std::vector<uint64_t>{0, 1, 2, 3}));
    EXPECT_EQ(s.hits(), 3u);
    EXPECT_EQ(s.misses(), 1u);
    const auto threads = rec.threads();
    EXPECT_EQ(threads[0], std::this_thread::get_id());
    for (int i = 1; i < 4; ++i) EXPECT_NE(threads[i], std::this_thread::get_id()) << i;
    expect_error([&] { s.frame(4); }, "recorded pictures: frame 4 asked for, but it has only 4 frame(s)");
    EXPECT_EQ(rec.reads().size(), 4u);
}

TEST(read_ahead_source, frames_asked_out_of_order_are_read_when_asked) {
    auto inner = std::make_unique<recording_source>(5);
    const recording_source& rec = *inner;
    hvp::read_ahead_source s(std::move(inner));
    EXPECT_TRUE(same(s.frame(0), picture(0)));
    EXPECT_TRUE(same(s.frame(3), picture(3)));  // frame 1 was read ahead in vain
    EXPECT_TRUE(same(s.frame(0), picture(0)));  // back: frame 4's read finished first (or never began)
    EXPECT_TRUE(same(s.frame(1), picture(1)));
    EXPECT_TRUE(same(s.frame(1), picture(1)));  // the same frame twice: read again
    EXPECT_EQ(s.hits(), 1u);                    // frame 1 after frame 0
    const auto reads = rec.reads();
    // The asked-for frames in order among them (0, 3, 0, 1, 1), whatever was read ahead between.
    std::vector<uint64_t> asked = {0, 3, 0, 1, 1};
    std::size_t k = 0;
    for (uint64_t r : reads)
        if (k < asked.size() && r == asked[k]) ++k;
    EXPECT_EQ(k, asked.size());
}

TEST(read_ahead_source, a_frame_that_fails_fails_when_asked_for_and_nothing_is_read_after_it) {
    auto inner = std::make_unique<recording_source>(5, 2);
    const recording_source& rec = *inner;
    hvp::read_ahead_source s(std::move(inner));
    EXPECT_TRUE(same(s.frame(0), picture(0)));
    EXPECT_TRUE(same(s.frame(1), picture(1)));  // frame 2 has failed ahead: not this frame's business
    expect_error([&] { s.frame(2); }, "recorded pictures: frame 2 is damaged");
    EXPECT_EQ(rec.reads(), (std::vector<uint64_t>{0, 1, 2}));
    // Asked again, it is read again (and fails again); a later frame can still be had.
    expect_error([&] { s.frame(2); }, "recorded pictures: frame 2 is damaged");
    EXPECT_TRUE(same(s.frame(4), picture(4)));
}

TEST(read_ahead_source, leaves_no_thread_behind) {
    const std::size_t before = threads_of_this_process();
    {
        hvp::read_ahead_source s(std::make_unique<recording_source>(3));
        EXPECT_EQ(threads_of_this_process(), before);  // none until a frame is read ahead
        s.frame(0);
        EXPECT_EQ(threads_of_this_process(), before + 1);
    }
    EXPECT_EQ(threads_of_this_process(), before);
    {
        // Destroyed while frame 1 may still be being read: the read finishes, the thread ends.
        hvp::read_ahead_source s(std::make_unique<recording_source>(3));
        s.frame(0);
    }
    EXPECT_EQ(threads_of_this_process(), before);
}

// The sources that read files read ahead, with the messages they always had.
TEST(read_ahead_source, sequences_folders_and_videos_read_ahead_and_fail_at_the_damaged_picture) {
    temp_dir d;
    write_damaged_sequence(d);
    std::string expected;
    try {
        imaging::load_picture(d / "s_2.png");
    } catch (const imaging::image_error& e) {
        expected = e.what();
    }
    ASSERT_NE(expected.find("s_2.png: corrupt or truncated PNG (libpng: "), std::string::npos) << expected;
    for (const auto& s : {hvp::make_sequence_source(d / "s_%d.png"), hvp::make_folder_source(d.path.string())}) {
        auto* ra = dynamic_cast<hvp::read_ahead_source*>(s.get());
        ASSERT_NE(ra, nullptr) << s->describe();
        EXPECT_TRUE(same(s->frame(0), picture(0)));
        EXPECT_TRUE(same(s->frame(1), picture(1)));
        try {
            s->frame(2);
            ADD_FAILURE() << "frame 2 is damaged";
        } catch (const frame_source_error& e) {
            EXPECT_EQ(std::string(e.what()), expected);
        }
        EXPECT_TRUE(same(s->frame(3), picture(3)));
        EXPECT_EQ(ra->hits(), 2u);  // frames 1 and 2 (which failed ahead)
    }
    const std::string clip = d / "clip.avi";
    {
        cv::VideoWriter w(clip, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(64, 48));
        ASSERT_TRUE(w.isOpened());
        for (int i = 0; i < 3; ++i) w.write(picture(i));
    }
    auto video = hvp::make_video_source(clip);
    auto unwrapped = dynamic_cast<hvp::read_ahead_source*>(video.get());
    ASSERT_NE(unwrapped, nullptr);
    cv::VideoCapture cap(clip);
    for (int i = 0; i < 3; ++i) {
        cv::Mat want;
        ASSERT_TRUE(cap.read(want));
        EXPECT_TRUE(same(video->frame(i), want)) << i;
    }
    EXPECT_EQ(unwrapped->hits(), 2u);
}

// A sequence decodes each picture into the pixels of one handed out before once
// nobody holds it (fresh memory costs a page fault each 4 KB), and never into one
// somebody still holds.
TEST(read_ahead_source, pictures_reuse_the_buffers_nobody_holds_and_never_one_that_is_held) {
    temp_dir d;
    for (int i = 0; i < 8; ++i) cv::imwrite(d / ("s_" + std::to_string(i) + ".png"), picture(i));
    const auto s = hvp::make_sequence_source(d / "s_%d.png");
    s->frame(0);
    const cv::Mat held = s->frame(1);  // kept to the end
    const uint8_t* first_buffer = nullptr;
    std::set<const uint8_t*> buffers;
    for (int i = 2; i < 8; ++i) {
        const cv::Mat m = s->frame(i);
        EXPECT_TRUE(same(m, picture(i))) << i;
        EXPECT_NE(m.data, held.data) << i;
        if (i == 2) first_buffer = m.data;
        buffers.insert(m.data);
    }
    EXPECT_TRUE(same(held, picture(1)));
    EXPECT_TRUE(buffers.count(first_buffer));
    EXPECT_LE(buffers.size(), 2u);  // frames 2..7 in two buffers: the one used and the one read ahead
}
