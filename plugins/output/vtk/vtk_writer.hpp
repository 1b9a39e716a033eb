// vtk: ParaView files of every frame. Particles go to <prefix>particles_<step>.vtp
// (PolyData points with orientation, semi-axes, shape tensor, velocities and
// forces), the gas cells to <prefix>cells_<step>.vti (ImageData cell data), and
// the collections <prefix>particles.pvd / <prefix>cells.pvd carry the times.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "ovoid/writer.hpp"
#include "vtk_data_array.hpp"
#include "vtk_pvd.hpp"

namespace ovoid::output {

class VtkWriter final : public Writer {
 public:
  static void declare(ParamSpecs& specs);
  VtkWriter(const ParamSet& params, const PluginContext& ctx);

  void write(const Frame& frame) override;
  void finish(const Frame& last, const std::string& status) override;
  // Continues the collections the folder holds (PvdCollection::resume).
  void resume(const Frame& at) override;
  void report(Figures& figures) const override;

 private:
  void write_file(PvdCollection& collection, const Frame& frame, const std::string& stem,
                  const std::string& ext, const std::string& content);

  std::string folder_;
  std::string prefix_;
  VtkEncoding encoding_ = VtkEncoding::binary;
  bool write_particles_ = true;
  bool write_cells_ = true;
  PvdCollection particle_series_;
  PvdCollection cell_series_;
  std::optional<std::uint64_t> last_step_;
  std::uint64_t bytes_written_ = 0;
};

}  // namespace ovoid::output
