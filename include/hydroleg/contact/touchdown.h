// Whether a sole is on the ground, from its measured vertical force with hysteresis: it lands
// when the force rises through `on_N` and lifts off when it falls through `off_N` (< on_N), so
// the light ringing of a loading or unloading sole does not toggle the state. Never from the clock.
#pragma once

#include <stdexcept>

namespace hydroleg {

class ContactHysteresis {
public:
    ContactHysteresis(double on_N, double off_N, bool initially_on)
        : on_N_(on_N), off_N_(off_N), on_(initially_on) {
        if (!(off_N >= 0) || !(on_N > off_N))
            throw std::invalid_argument("contact hysteresis: need 0 <= off_N < on_N");
    }
    /// Feeds one tick's vertical sole force [N]; returns whether the sole is on the ground.
    bool update(double fz) {
        if (!on_ && fz > on_N_) on_ = true, ++touchdowns_;
        else if (on_ && fz < off_N_) on_ = false, ++liftoffs_;
        return on_;
    }
    bool on() const { return on_; }
    int touchdowns() const { return touchdowns_; }
    int liftoffs() const { return liftoffs_; }

private:
    double on_N_, off_N_;
    bool on_;
    int touchdowns_ = 0, liftoffs_ = 0;
};

}  // namespace hydroleg
