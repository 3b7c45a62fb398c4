#include "ml501_board.h"

#include "hvp/hw/camera_driver_regs.h"
#include "hvp/hw/ch7301c_regs.h"
#include "hvp/hw/ov7720_regs.h"

using namespace sc_core;

namespace hvp {
namespace {

// The bus maps the DDR2 region of the memory map onto the module: the two sizes are one.
static_assert(ddr2_geometry::size_bytes == board::ddr2.size, "memory_map.h's DDR2 region is the module's size");

sc_time period_of(double mhz) { return sc_time(1.0 / mhz, SC_US); }

mig_config mig_for(const board_config& c) {
    mig_config m;
    m.controller_clock = period_of(c.clock_mhz);
    m.clock_ratio = c.mig_clock_ratio;
    m.sync_quantum = period_of(c.clock_mhz) * double(c.mig_sync_quantum_clocks);
    m.burst_length = c.mig_burst_length;
    m.posted_writes = c.mig_posted_writes;
    m.wdf_depth = c.mig_wdf_depth;
    m.cmd_latency = c.mig_cmd_latency;
    m.read_latency = c.mig_read_latency;
    m.policy.refresh = c.ddr2_refresh;
    return m;
}

ddr2_config ddr2_for(const board_config& c) {
    ddr2_config d;
    d.grade = c.memory_grade;
    return d;
}

ov7720_config sensor_config(const board_config& c, sc_time offset) {
    ov7720_config s;
    s.xclk_hz = c.sensor_xclk_hz;
    s.phase_offset = offset;
    return s;
}

}  // namespace

ml501_board::ml501_board(sc_module_name name, const board_config& cfg, std::unique_ptr<frame_source> left,
                         std::unique_ptr<frame_source> right, controller::program firmware)
    : sc_module(name),
      clock_(period_of(cfg.clock_mhz)),
      cfg_(cfg),
      system_bus("system_bus"),
      memory("ddr2", ddr2_for(cfg)),
      memory_controller("mig", memory, mig_for(cfg)),
      sccb_left_bus("sccb_left"),
      sccb_right_bus("sccb_right"),
      dvi_i2c_bus("dvi_i2c"),
      sensor_left("sensor_left", std::move(left), sensor_config(cfg, SC_ZERO_TIME)),
      sensor_right("sensor_right", std::move(right), sensor_config(cfg, cfg.right_sensor_offset)),
      camera_left("camera_left", clock_),
      camera_right("camera_right", clock_),
      sccb_left("sccb_left_master", sccb_left_bus, clock_),
      sccb_right("sccb_right_master", sccb_right_bus, clock_),
      dvi_i2c("dvi_i2c_master", dvi_i2c_bus, clock_),
      accel("harris_accel", clock_, cfg.arch, cfg.timing),
      cmod("cmod", clock_),
      stereo("stereo_matcher", clock_, cfg.stereo),
      dvi_encoder("ch7301c"),
      display("display", dvi_encoder, clock_, cfg.dvi_refresh_always),
      cpu("controller", clock_, std::move(firmware)) {
    accel.set_host_threads(cfg.host_threads, cfg.host_busy);
    // Sensors on their own SCCB buses (both answer 0x21); the encoder on the DVI I2C.
    if (cfg.fit_left_sensor) sccb_left_bus.attach(ov7720_regs::sccb_address, sensor_left);
    if (cfg.fit_right_sensor) sccb_right_bus.attach(ov7720_regs::sccb_address, sensor_right);
    if (cfg.fit_dvi_encoder) dvi_i2c_bus.attach(ch7301c_regs::i2c_address, dvi_encoder);
    sensor_left.dvp(camera_left);
    sensor_right.dvp(camera_right);
    cmod.attach_camera(0, camera_left);
    cmod.attach_camera(1, camera_right);

    // Initiators: the controller, the accelerator's and the CMOD's datapaths, the DVI driver.
    cpu.bus.bind(system_bus.in);
    accel.mem.bind(system_bus.in);
    cmod.mem.bind(system_bus.in);
    display.bus.bind(system_bus.in);
    stereo.mem.bind(system_bus.in);
    stereo.attach_coordinate_brs(accel.coord_br(0), accel.coord_br(1));

    // The memory map (memory_map.h).
    system_bus.map(memory_controller.socket, board::ddr2.base, board::ddr2.size, board::ddr2.name);
    system_bus.map(accel.socket, board::accel.base, board::accel.size, board::accel.name);
    system_bus.map(cmod.socket, board::cmod.base, board::cmod.size, board::cmod.name);
    system_bus.map(camera_left.socket, board::camera_left.base, board::camera_left.size, board::camera_left.name);
    system_bus.map(camera_right.socket, board::camera_right.base, board::camera_right.size, board::camera_right.name);
    system_bus.map(sccb_left.socket, board::sccb_left.base, board::sccb_left.size, board::sccb_left.name);
    system_bus.map(sccb_right.socket, board::sccb_right.base, board::sccb_right.size, board::sccb_right.name);
    system_bus.map(dvi_i2c.socket, board::i2c_dvi.base, board::i2c_dvi.size, board::i2c_dvi.name);
    system_bus.map(display.socket, board::display.base, board::display.size, board::display.name);
    system_bus.map(accel.coord_br(0).port_b, board::coord_left.base, board::coord_left.size, board::coord_left.name);
    system_bus.map(accel.coord_br(1).port_b, board::coord_right.base, board::coord_right.size, board::coord_right.name);
    system_bus.map(stereo.socket, board::stereo.base, board::stereo.size, board::stereo.name);
    system_bus.map(stereo.result_br().port_b, board::stereo_result.base, uint32_t(stereo.result_br().size_bytes()),
                   board::stereo_result.name);

    // Interrupt lines.
    irq_lines[board::IRQ_ACCEL] = &accel.irq;
    irq_lines[board::IRQ_CMOD] = &cmod.irq;
    irq_lines[board::IRQ_CAMERA_LEFT] = &camera_left.irq;
    irq_lines[board::IRQ_CAMERA_RIGHT] = &camera_right.irq;
    irq_lines[board::IRQ_SCCB_LEFT] = &sccb_left.irq;
    irq_lines[board::IRQ_SCCB_RIGHT] = &sccb_right.irq;
    irq_lines[board::IRQ_I2C_DVI] = &dvi_i2c.irq;
    irq_lines[board::IRQ_DISPLAY] = &display.irq;
    irq_lines[board::IRQ_STEREO] = &stereo.irq;
    for (unsigned i = 0; i < board::IRQ_COUNT; ++i) cpu.irq[i].bind(*irq_lines[i]);
}

}  // namespace hvp
