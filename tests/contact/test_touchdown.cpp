// Touchdown and lift-off from the sole force with hysteresis.
#include "hydroleg/contact/touchdown.h"

#include <doctest/doctest.h>

#include <stdexcept>

using namespace hydroleg;

TEST_CASE("contact hysteresis: lands above on_N, lifts below off_N, ignores ringing between") {
    ContactHysteresis c(60, 20, false);
    CHECK_FALSE(c.update(50));
    CHECK(c.update(61));
    CHECK(c.touchdowns() == 1);
    for (double f : {55.0, 25.0, 45.0, 21.0, 59.0}) CHECK(c.update(f));  // ringing inside the band
    CHECK_FALSE(c.update(19));
    CHECK(c.liftoffs() == 1);
    for (double f : {25.0, 59.0, 40.0}) CHECK_FALSE(c.update(f));
    CHECK(c.update(800));
    CHECK(c.touchdowns() == 2);
    CHECK_THROWS_AS(ContactHysteresis(20, 60, true), std::invalid_argument);
}
