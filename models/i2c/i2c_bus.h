// The slave side of an I2C (or SCCB) bus, as plain C++: no SystemC here.
//
// A bus carries one master and any number of slaves, each registered with its
// 7-bit address. The board has three buses (the SCCB of each OV7720, both at
// 0x21, and the CH7301C's I2C at 0x76), so the address alone does not name a
// chip: each bus is its own object. The master (hvp::i2c_master) drives the bus
// condition by condition and models the time; slaves only see the bytes.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

namespace hvp {

class i2c_device {
public:
    virtual ~i2c_device() = default;
    // START (or repeated START) addressed to this device; return false to NACK
    // the address byte, e.g. for a direction the device does not serve.
    virtual bool i2c_start(bool read) = 0;
    // A byte written by the master; true = ACK.
    virtual bool i2c_write(uint8_t byte) = 0;
    // A byte the master reads; `last` is true when the master will NACK it.
    virtual uint8_t i2c_read(bool last) = 0;
    // STOP, or the master addressing another device.
    virtual void i2c_stop() = 0;
};

// The register-file slave both the OV7720 (SCCB) and the CH7301C are: the first
// byte written after a START for write selects a register, further bytes write it
// and the next ones (auto-increment); reads return registers from the selected one
// on. A read START keeps the selection, so a write of the address, STOP, and a
// read START (SCCB's two-phase read) or a repeated START both work.
class i2c_register_device : public i2c_device {
public:
    virtual uint8_t read_register(uint8_t address) const = 0;
    virtual void write_register(uint8_t address, uint8_t value) = 0;

    bool i2c_start(bool read) override {
        if (!read) have_sub_address_ = false;
        return true;
    }
    bool i2c_write(uint8_t byte) override {
        if (have_sub_address_) {
            write_register(sub_address_++, byte);
        } else {
            sub_address_ = byte;
            have_sub_address_ = true;
        }
        return true;
    }
    uint8_t i2c_read(bool) override { return read_register(sub_address_++); }
    void i2c_stop() override {}

private:
    uint8_t sub_address_ = 0;
    bool have_sub_address_ = false;
};

class i2c_error : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

class i2c_bus {
public:
    explicit i2c_bus(std::string name) : name_(std::move(name)) {}

    // Throws i2c_error for an address outside 0x08..0x77 or one already taken.
    void attach(uint8_t address, i2c_device& device);
    i2c_device* find(uint8_t address) const;
    const std::string& name() const { return name_; }

    // Bus conditions, in the master's order. start() returns the address ACK
    // (false for an absent address); write() returns the data ACK (false when no
    // device is addressed); read() returns 0xFF (the idle bus) when none is.
    bool start(uint8_t address, bool read);
    bool write(uint8_t byte);
    uint8_t read(bool last);
    void stop();

    // The device addressed since the last START, if it acknowledged.
    i2c_device* active() const { return active_; }

private:
    std::string name_;
    std::map<uint8_t, i2c_device*> devices_;
    i2c_device* active_ = nullptr;
};

}  // namespace hvp
