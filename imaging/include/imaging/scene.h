// The built-in synthetic scene: deterministic, needs no file, and knows where
// its corners are. Flat-coloured polygons stand at several depths in front of a
// smooth background (a gradient too gentle to make corners of its own); seen by
// the right camera each object is shifted left by its disparity.
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace imaging {

struct scene_corner {
    int row, col;
    int object;  // index of the object it belongs to
};

struct scene_view {
    cv::Mat bgr;                        // 8-bit BGR picture
    std::vector<scene_corner> corners;  // the true corners visible in this view
};

struct stereo_scene {
    scene_view left, right;
    std::vector<int> disparity;  // per object, in pixels (left col - right col)
};

// A single view (the left camera's) of the scene at the given size.
scene_view make_scene(int width = 640, int height = 480);

// Both views; objects nearer the cameras have larger disparities.
stereo_scene make_stereo_scene(int width = 640, int height = 480);

// The same scene with texture, for stereo matching: a fine deterministic grain of
// one RGB555 step (8 levels of 8 bits) on every surface. An object's grain moves
// with it, so the right view shows it shifted by exactly the object's disparity;
// the background's is fixed (it is at infinity). The grain is far below the
// Harris threshold, so the corners (and the lists) are those of make_stereo_scene.
// The camera models' built-in input.
stereo_scene make_textured_stereo_scene(int width = 640, int height = 480);
// One view of it (0 the left, 1 the right), for a camera that needs only its own.
scene_view make_textured_scene_view(int view, int width = 640, int height = 480);

// A chessboard of `squares` x `squares` cells of `cell` pixels, offset by `margin`
// from the top-left of a width x height grey picture; its inner corners are the
// points where four cells meet (row, col of the first pixel below-right of the point).
scene_view make_checkerboard(int width, int height, int cell, int margin);

}  // namespace imaging
