//! \file snapshot_writer.hpp
//! \brief Particle snapshots for ParaView: particles_NNNNNN.h5 (HDF5, float64) with groups /fluid and
//! /walls (x, y, z as one N x 3 array "position", velocity, density, pressure, phase, id), and one
//! particles.xdmf temporal collection (Polyvertex topology) rewritten after every snapshot. Every file
//! is written to a temporary name and renamed, so a killed run never leaves a truncated file.
#pragma once

#include <string>
#include <vector>

#include "particles/particles.hpp"

namespace sph::io {

class SnapshotWriter {
 public:
  //! `dir` is the output folder; `phases` the phase names (written as an attribute).
  SnapshotWriter(std::string dir, std::vector<std::string> phases, std::string git_sha);

  //! `surface`: the free-surface class per fluid particle (0 interior, 1 surface, 2 splash, -1 light
  //! phase; physics/free_surface.hpp), written as /fluid/surface when not empty.
  template <int D>
  void write(const Fluid<D>& f, const Walls<D>& w, long step, Real t, const std::vector<int>& surface = {});

  const std::vector<std::string>& files() const { return files_; }
  //! After a restart: lists the snapshots already in the folder up to `last_step` in the XDMF again.
  void adopt_existing(long last_step);

 private:
  void write_xdmf() const;
  std::string dir_;
  std::vector<std::string> phases_;
  std::string sha_;
  struct Entry {
    std::string file;
    Real t;
    Index n_fluid, n_walls;
    bool surface;
  };
  std::vector<Entry> entries_;
  std::vector<std::string> files_;
};

}  // namespace sph::io
