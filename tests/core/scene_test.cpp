// Synthetic scenes with known corners: every true corner is found within one
// pixel, and hardly anything else is; and the corners agree with OpenCV's
// floating-point cornerHarris where the two should.
#include "imaging/scene.h"
#include "harris/pipeline.h"
#include "imaging/rgb555.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace {

using harris::corner;

// Chebyshev distance: "within one pixel" means a neighbouring pixel at most.
int distance(int r0, int c0, int r1, int c1) { return std::max(std::abs(r0 - r1), std::abs(c0 - c1)); }

struct match_result {
    int missed = 0, spurious = 0;
};

match_result match(const std::vector<imaging::scene_corner>& truth, const std::vector<corner>& found, int border, int w,
                   int h, int tolerance = 1) {
    match_result m;
    for (const auto& t : truth) {
        if (t.row < border || t.col < border || t.row >= h - border || t.col >= w - border) continue;
        bool hit = false;
        for (const auto& f : found) hit |= distance(t.row, t.col, f.row, f.col) <= tolerance;
        if (!hit) {
            ++m.missed;
            ADD_FAILURE() << "true corner (" << t.row << "," << t.col << ") not found within " << tolerance << " px";
        }
    }
    for (const auto& f : found) {
        bool near = false;
        for (const auto& t : truth) near |= distance(t.row, t.col, f.row, f.col) <= tolerance;
        m.spurious += !near;
    }
    return m;
}

harris::frame_result run(const cv::Mat& bgr) { return harris::detect_corners(imaging::to_rgb555(bgr), {}); }

TEST(scenes, built_in_scene_every_corner_found_within_one_pixel) {
    const auto scene = imaging::make_scene();
    const auto r = run(scene.bgr);
    const auto m = match(scene.corners, r.corners, 5, 640, 480);
    EXPECT_EQ(m.missed, 0);
    EXPECT_LE(m.spurious, 2);
    EXPECT_EQ(scene.corners.size(), 20u);
}

// A camera's source renders only its own view: the same pixels and corners as that view
// of the whole textured scene, the left one for 0 and the right one for 1.
TEST(scenes, one_textured_view_is_that_view_of_the_stereo_scene) {
    for (auto [w, h] : {std::pair{640, 480}, {320, 240}}) {
        const auto both = imaging::make_textured_stereo_scene(w, h);
        const imaging::scene_view* views[2] = {&both.left, &both.right};
        ASSERT_GT(cv::norm(both.left.bgr, both.right.bgr, cv::NORM_L1), 0);  // a swap would show
        for (int v = 0; v < 2; ++v) {
            const auto one = imaging::make_textured_scene_view(v, w, h);
            ASSERT_EQ(one.bgr.size(), views[v]->bgr.size());
            EXPECT_EQ(cv::norm(one.bgr, views[v]->bgr, cv::NORM_INF), 0) << "view " << v << " at " << w << "x" << h;
            ASSERT_EQ(one.corners.size(), views[v]->corners.size());
            for (std::size_t i = 0; i < one.corners.size(); ++i) {
                EXPECT_EQ(one.corners[i].row, views[v]->corners[i].row);
                EXPECT_EQ(one.corners[i].col, views[v]->corners[i].col);
            }
        }
    }
}

TEST(scenes, built_in_scene_at_other_sizes) {
    for (auto [w, h] : {std::pair{320, 240}, {160, 120}}) {
        const auto scene = imaging::make_scene(w, h);
        const auto r = run(scene.bgr);
        const auto m = match(scene.corners, r.corners, 5, w, h);
        EXPECT_EQ(m.missed, 0) << w << "x" << h;
        EXPECT_LE(m.spurious, 2) << w << "x" << h;
    }
}

TEST(scenes, checkerboards_every_inner_corner_found) {
    for (auto [cell, offset] : {std::pair{16, 8}, {20, 13}, {33, 30}}) {
        const auto board = imaging::make_checkerboard(320, 240, cell, offset);
        const auto r = run(board.bgr);
        const auto m = match(board.corners, r.corners, 6, 320, 240);
        EXPECT_EQ(m.missed, 0) << "cell " << cell;
        EXPECT_LE(m.spurious, 4) << "cell " << cell;
    }
}

TEST(scenes, rotated_squares_corners_found) {
    for (double angle : {0.0, 10.0, 20.0, 30.0}) {
        cv::Mat img(240, 320, CV_8UC3, cv::Scalar(40, 40, 40));
        const cv::RotatedRect rr(cv::Point2f(160, 120), cv::Size2f(100, 100), float(angle));
        cv::Point2f v[4];
        rr.points(v);
        std::vector<cv::Point> pts;
        std::vector<imaging::scene_corner> truth;
        for (auto& p : v) {
            pts.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
            truth.push_back({pts.back().y, pts.back().x, 0});
        }
        cv::fillConvexPoly(img, pts, cv::Scalar(200, 220, 30), cv::LINE_8);
        const auto r = run(img);
        const auto m = match(truth, r.corners, 5, 320, 240);
        EXPECT_EQ(m.missed, 0) << "angle " << angle;
        EXPECT_LE(m.spurious, 2) << "angle " << angle;
    }
}

TEST(scenes, polygons_drawn_with_opencv_corners_found) {
    cv::Mat img(240, 320, CV_8UC3, cv::Scalar(200, 200, 200));
    std::vector<imaging::scene_corner> truth;
    auto poly = [&](std::vector<cv::Point> pts, cv::Scalar colour) {
        cv::fillPoly(img, std::vector<std::vector<cv::Point>>{pts}, colour, cv::LINE_8);
        for (auto& p : pts) truth.push_back({p.y, p.x, 0});
    };
    poly({{30, 30}, {120, 30}, {120, 90}, {30, 90}}, {20, 20, 200});
    poly({{180, 40}, {260, 60}, {240, 130}, {170, 110}}, {20, 150, 20});  // a quadrilateral with near-right angles
    poly({{40, 150}, {140, 150}, {140, 220}, {40, 220}}, {150, 20, 20});
    const auto r = run(img);
    const auto m = match(truth, r.corners, 5, 320, 240);
    EXPECT_EQ(m.missed, 0);
    EXPECT_LE(m.spurious, 3);
}

// OpenCV's float Harris on the grey picture, with its own 7x7 local maxima above a
// noise floor. The floor is low because grey conversion flattens colour contrast:
// the scene's red-on-grey rectangle, a strong colour corner, answers at 3e-4 of the
// strongest grey response.
std::vector<cv::Point> opencv_maxima(const cv::Mat& bgr) {
    cv::Mat grey, f, response, dilated;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    grey.convertTo(f, CV_32F);
    cv::cornerHarris(f, response, 5, 5, 1.0 / 16, cv::BORDER_REFLECT_101);
    double max_value = 0;
    cv::minMaxLoc(response, nullptr, &max_value);
    cv::dilate(response, dilated, cv::Mat::ones(7, 7, CV_8U));
    std::vector<cv::Point> out;
    for (int r = 0; r < response.rows; ++r)
        for (int c = 0; c < response.cols; ++c) {
            const float v = response.at<float>(r, c);
            if (v > 1e-5 * max_value && v == dilated.at<float>(r, c)) out.emplace_back(c, r);
        }
    return out;
}

double share_near_opencv(const cv::Mat& bgr) {
    const auto ours = run(bgr).corners;
    const auto theirs = opencv_maxima(bgr);
    if (ours.empty()) return 0;
    int near = 0;
    for (const auto& c : ours) {
        bool hit = false;
        for (const auto& p : theirs) hit |= distance(c.row, c.col, p.y, p.x) <= 2;
        near += hit;
    }
    return double(near) / ours.size();
}

TEST(opencv, our_corners_lie_near_opencv_harris_maxima) {
    EXPECT_GE(share_near_opencv(imaging::make_scene().bgr), 0.9);
    EXPECT_GE(share_near_opencv(imaging::make_checkerboard(320, 240, 20, 13).bgr), 0.9);
    cv::Mat img(240, 320, CV_8UC3, cv::Scalar(30, 30, 30));
    cv::fillConvexPoly(img, std::vector<cv::Point>{{100, 40}, {200, 80}, {160, 180}, {60, 140}},
                       cv::Scalar(240, 240, 240));
    EXPECT_GE(share_near_opencv(img), 0.9);
}

}  // namespace
