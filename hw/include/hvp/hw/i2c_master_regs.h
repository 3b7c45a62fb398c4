// Register map of hvp::i2c_master, the FPGA's SCCB/I2C controller (one per bus).
// Shared by the model and the firmware, so the two cannot disagree. No SystemC.
//
// Use: write ADDR (7-bit address, bit 7 = read), then CMD = START; wait for DONE
// (interrupt or polling STATUS); then CMD = WRITE with TXDATA, or READ /
// READ_LAST (RXDATA holds the byte), each waiting for DONE; CMD = STOP at the end.
// STATUS.NACK says the address or a data byte was not acknowledged (an absent
// device); the controller never waits for a slave, so no command hangs. A command
// takes ADDR and TXDATA as they are when CMD is written, and clears DONE only; NACK
// and the errors stay until written 1. A refused command (CMD_ERR: busy, no START,
// unknown; DIR_ERR: a WRITE while addressed for read or a READ for write) sends
// nothing and sets DONE at once when the master is idle, so a driver waiting for DONE
// never hangs on it; DIR_ERR comes with NACK set too, so check DIR_ERR before NACK.
//
// Bus time per command, in SCL periods (1/100 kHz or 1/400 kHz):
//   START + address byte = 1 + 9, WRITE = 9, READ / READ_LAST = 9, STOP = 1
// (a byte is 8 data bits and the ACK bit; START and STOP one period each).
#pragma once

#include <cstdint>

namespace hvp::i2c_regs {

constexpr uint32_t CTRL = 0x00;    // RW
constexpr uint32_t ADDR = 0x04;    // RW: [6:0] 7-bit address, bit 7 read (1) / write (0)
constexpr uint32_t TXDATA = 0x08;  // RW: [7:0] the byte the next WRITE sends
constexpr uint32_t RXDATA = 0x0C;  // RO: [7:0] the byte the last READ received
constexpr uint32_t CMD = 0x10;     // RW: writing starts a command; reads the last one
constexpr uint32_t STATUS = 0x14;  // RO bits + write-1-to-clear sticky bits

// CTRL
constexpr uint32_t CTRL_FAST = 1u << 0;    // 400 kHz SCL; clear = 100 kHz
constexpr uint32_t CTRL_IRQ_EN = 1u << 1;  // irq = DONE while set

// ADDR
constexpr uint32_t ADDR_READ = 1u << 7;

// CMD values
constexpr uint32_t CMD_START = 1;      // (repeated) START, then the address byte of ADDR
constexpr uint32_t CMD_WRITE = 2;      // send TXDATA
constexpr uint32_t CMD_READ = 3;       // receive a byte into RXDATA and ACK it
constexpr uint32_t CMD_READ_LAST = 4;  // receive a byte and NACK it (the last of a read)
constexpr uint32_t CMD_STOP = 5;       // STOP

// STATUS
constexpr uint32_t STATUS_BUSY = 1u << 0;     // a command is on the bus
constexpr uint32_t STATUS_DONE = 1u << 1;     // sticky: the last command finished
constexpr uint32_t STATUS_NACK = 1u << 2;     // sticky: address or data byte not acknowledged
constexpr uint32_t STATUS_DIR_ERR = 1u << 3;  // sticky: WRITE while addressed for read or READ for write
constexpr uint32_t STATUS_CMD_ERR = 1u << 4;  // sticky: command while busy, unknown, or outside START..STOP
constexpr uint32_t STATUS_OWNED = 1u << 5;    // between a START and its STOP
constexpr uint32_t STATUS_STICKY = STATUS_DONE | STATUS_NACK | STATUS_DIR_ERR | STATUS_CMD_ERR;

// SCL periods a command occupies the bus (see the header comment).
constexpr unsigned bits_start = 1 + 9;
constexpr unsigned bits_byte = 9;
constexpr unsigned bits_stop = 1;
constexpr uint32_t scl_standard_hz = 100000;
constexpr uint32_t scl_fast_hz = 400000;

}  // namespace hvp::i2c_regs
