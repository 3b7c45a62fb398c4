#include "imaging/corners_io.h"
#include "imaging/rgb555.h"

#include <opencv2/imgproc.hpp>

#include <fstream>

namespace imaging {

void write_corners_csv(std::ostream& out, const std::vector<harris::corner>& corners, bool with_cm) {
    out << (with_cm ? "row,col,cm\n" : "row,col\n");
    for (const auto& c : corners) {
        out << c.row << ',' << c.col;
        if (with_cm) out << ',' << c.cm;
        out << '\n';
    }
}

void write_corners_csv(const std::string& path, const std::vector<harris::corner>& corners, bool with_cm) {
    std::ofstream f(path);
    if (!f) throw image_error(path + ": cannot be written");
    write_corners_csv(f, corners, with_cm);
    f.flush();
    if (!f) throw image_error(path + ": write failed");
}

void mark_corners(cv::Mat& bgr, const std::vector<harris::corner>& corners) {
    for (const auto& c : corners)
        cv::rectangle(bgr, cv::Point(c.col - 2, c.row - 2), cv::Point(c.col + 2, c.row + 2), cv::Scalar(0, 0, 255), 1,
                      cv::LINE_8);
}

}  // namespace imaging
