// The controller's (CMOD's) data mover for capture and display: copies each full
// camera row BR into DDR2 while both sensors stream, and unpacks an image from
// DDR2 into a frame buffer for the DVI driver. Register map: cmod_regs.h.
//
// Ports: register target `socket`, memory initiator `mem` (to the bus), `irq`.
// attach_camera() wires a camera driver's row-ready strobe and its row BRs, as the
// hardware wires them; the copies themselves are timed DDR2 writes through `mem`.
#pragma once

#include "camera_driver.h"
#include "register_device.h"

#include <tlm_utils/simple_initiator_socket.h>

#include <deque>

namespace hvp {

class cmod_datapath : public register_device {
public:
    tlm_utils::simple_initiator_socket<cmod_datapath> mem;
    sc_core::sc_signal<bool> irq;

    cmod_datapath(sc_core::sc_module_name name, sc_core::sc_time clock_period);

    // camera 0 is the left one, 1 the right.
    void attach_camera(unsigned index, camera_driver& driver);

    uint64_t capture_clocks() const { return capture_clocks_; }  // last capture, arm to done

private:
    struct pending_row {
        unsigned camera, br;
        camera_driver::row_info info;
    };
    void write_ctrl(uint32_t v);
    void on_row(unsigned camera, unsigned br, const camera_driver::row_info& info);
    void capture_thread();
    void blit_thread();
    bool move(tlm::tlm_command cmd, uint64_t addr, uint8_t* data, uint32_t len, sc_core::sc_time& t);
    void error(const std::string& why);
    void drive_irq();
    void update_irq() { irq_ev_.notify(sc_core::SC_ZERO_TIME); }

    camera_driver* cams_[2] = {nullptr, nullptr};
    std::deque<pending_row> rows_;
    sc_core::sc_event row_ev_, blit_ev_, irq_ev_;
    uint32_t ctrl_ = 0, status_ = 0;
    uint32_t base_[2] = {0, 0}, stride_ = 8192, width_ = 640, height_ = 480, blit_src_ = 0, blit_dst_ = 0;
    uint32_t rows_done_[2] = {0, 0}, frame_[2] = {0, 0};
    bool armed_[2] = {false, false}, started_[2] = {false, false};
    sc_core::sc_time capture_start_;
    uint64_t capture_clocks_ = 0;
};

}  // namespace hvp
