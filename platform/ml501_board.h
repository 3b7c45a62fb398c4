// The virtual ML501: every model of the board, bound as the paper's system is
// wired, with the memory map of memory_map.h. Read it as the board's schematic:
// the constructor instantiates, maps and binds; nothing else happens here.
#pragma once

#include "bus.h"
#include "camera_driver.h"
#include "ch7301c.h"
#include "cmod_datapath.h"
#include "controller.h"
#include "ddr2.h"
#include "display_controller.h"
#include "frame_source.h"
#include "harris_accel.h"
#include "hvp/hw/memory_map.h"
#include "i2c_master.h"
#include "mig.h"
#include "ov7720.h"
#include "stereo_matcher.h"

#include <atomic>
#include <memory>
#include <string>

namespace hvp {

struct board_config {
    double clock_mhz = 100.0;                  // system clock: controller, accelerator, MIG user side (paper)
    accel_arch arch = accel_arch::shared;      // the paper's second option
    accel_timing timing;                       // pipeline depths, data buffer (accel_timing.h)
    const ddr2_grade* memory_grade = nullptr;  // nullptr: DDR2-400, the slower grade seen on this module
    unsigned mig_clock_ratio = 1;              // memory clocks per system clock (1: 128 bits a clock, the paper's)
    uint64_t mig_sync_quantum_clocks = 100;    // MIG time order across initiators (mig_config::sync_quantum)
    // The MIG's and the DDR2's own knobs (docs/memory.md), defaulting to mig_config's and
    // ddr2_policy's own values, which say what each is.
    unsigned mig_burst_length = mig_config{}.burst_length;
    bool mig_posted_writes = mig_config{}.posted_writes;
    unsigned mig_wdf_depth = mig_config{}.wdf_depth;
    unsigned mig_cmd_latency = mig_config{}.cmd_latency;
    unsigned mig_read_latency = mig_config{}.read_latency;
    bool ddr2_refresh = ddr2_policy{}.refresh;
    uint64_t sensor_xclk_hz = 24000000;                                            // the OV7720's typical XCLK
    sc_core::sc_time right_sensor_offset = sc_core::sc_time(1.5, sc_core::SC_MS);  // the sensors run free
    // The DVI driver scans DDR2 only for a presented frame (true: every 60 Hz refresh,
    // which then competes with the accelerator for the DDR2 port from the 2nd frame on).
    bool dvi_refresh_always = false;
    // Parts fitted on the board: a firmware developer can take one off to see the
    // firmware's error path (a sensor off the header, the DVI encoder absent).
    bool fit_left_sensor = true, fit_right_sensor = true, fit_dvi_encoder = true;
    // Host threads for the accelerator's arithmetic (harris_accel::set_host_threads): how
    // fast the simulation runs, never what it computes.
    unsigned host_threads = 2;
    // The program's other threads at work (imaging/background_work.h), whose cores the
    // accelerator's helpers leave them; null: none.
    const std::atomic<int>* host_busy = nullptr;
    // The stereo matcher (issue 14): always on the board, idle unless the firmware starts it.
    stereo_timing stereo;
};

class ml501_board : public sc_core::sc_module {
public:
    ml501_board(sc_core::sc_module_name name, const board_config& cfg, std::unique_ptr<frame_source> left,
                std::unique_ptr<frame_source> right, controller::program firmware);

    const board_config& config() const { return cfg_; }
    sc_core::sc_time clock_period() const { return clock_; }

private:
    // Declared before the parts: they are made with them.
    sc_core::sc_time clock_;
    board_config cfg_;

public:
    // Memory path.
    bus system_bus;
    ddr2 memory;
    mig memory_controller;
    // Cameras.
    i2c_bus sccb_left_bus, sccb_right_bus, dvi_i2c_bus;
    ov7720 sensor_left, sensor_right;
    camera_driver camera_left, camera_right;
    i2c_master sccb_left, sccb_right, dvi_i2c;
    // The accelerator and the controller's datapath.
    harris_accel accel;
    cmod_datapath cmod;
    // The stereo matcher, reading the accelerator's coordinate BRs (issue 14).
    stereo_matcher stereo;
    // Display.
    ch7301c dvi_encoder;
    display_controller display;
    // The controller the firmware runs on, and the interrupt lines into it.
    controller cpu;
    sc_core::sc_signal<bool>* irq_lines[board::IRQ_COUNT];
};

}  // namespace hvp
