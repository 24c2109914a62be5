//! \file key_meanings.hpp
//! \brief The unit and one-line meaning of every case-file key, for `slamsph keys` (the type, default and
//! allowed values come from the readers: io::KeyLog).
#pragma once

#include <vector>

namespace sph::app {

struct KeyMeaning {
  const char* builder;  //!< the builder whose [geometry] has the key; "" for every key outside [geometry]
  const char* path;     //!< dotted path, array-of-table elements as [] ("phase[].rho0", "geometry.gap")
  const char* unit;     //!< SI unit, "-" for none
  const char* meaning;  //!< one line
};

const std::vector<KeyMeaning>& key_meanings();

}  // namespace sph::app
