#include "i2c_bus.h"

#include <sstream>

namespace hvp {

void i2c_bus::attach(uint8_t address, i2c_device& device) {
    std::ostringstream m;
    m << name_ << ": I2C address 0x" << std::hex << unsigned(address);
    // 0x00..0x07 and 0x78..0x7F are reserved by the I2C specification.
    if (address < 0x08 || address > 0x77) throw i2c_error(m.str() + " is reserved or not 7-bit");
    if (devices_.count(address)) throw i2c_error(m.str() + " is already taken");
    devices_[address] = &device;
}

i2c_device* i2c_bus::find(uint8_t address) const {
    auto it = devices_.find(address);
    return it == devices_.end() ? nullptr : it->second;
}

bool i2c_bus::start(uint8_t address, bool read) {
    // A repeated START to another device ends the previous one's transfer.
    if (active_) active_->i2c_stop();
    active_ = find(address);
    if (active_ && !active_->i2c_start(read)) active_ = nullptr;
    return active_ != nullptr;
}

bool i2c_bus::write(uint8_t byte) { return active_ && active_->i2c_write(byte); }

uint8_t i2c_bus::read(bool last) { return active_ ? active_->i2c_read(last) : 0xFF; }

void i2c_bus::stop() {
    if (active_) active_->i2c_stop();
    active_ = nullptr;
}

}  // namespace hvp
