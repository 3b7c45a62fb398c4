// Corner lists as files and as marks on a picture. The CSV formats are contracts
// that firmware developers diff against: keep them stable.
#pragma once

#include "harris/pipeline.h"

#include <opencv2/core.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace imaging {

// "row,col,cm" header, then one corner a line, in the order given (raster order).
void write_corners_csv(std::ostream& out, const std::vector<harris::corner>& corners, bool with_cm = true);
// Throws image_error when the file cannot be written.
void write_corners_csv(const std::string& path, const std::vector<harris::corner>& corners, bool with_cm = true);

// Draws a mark at each corner (a small red square outline), as the board does.
void mark_corners(cv::Mat& bgr, const std::vector<harris::corner>& corners);

// Writes a PNG (or any format OpenCV writes); throws image_error on failure.
void save_picture(const std::string& path, const cv::Mat& picture);

}  // namespace imaging
