#include "effects/output/vtk_output.h"

#include <cstdio>
#include <filesystem>

#include "effects/mooring/mooring_edem.h"
#include "effects/output/vtk_writer.h"
#include "effects/state_fields.h"

namespace shelter {

std::vector<StageAccess> VtkOutput::access() const {
  using namespace field;
  // Without fluid the snapshots hold empty fluid sets and the lines: nothing sets fluid.p.
  std::vector<std::string> reads = {kFluidPos, kFluidVel, kClock};
  if (has_fluid_) reads.insert(reads.end(), {kFluidRho, kFluidP});
  if (has_body_) reads.insert(reads.end(), {kBodyPos, kBodyP});
  std::vector<std::string> first = reads;
  first.insert(first.end(), {kWallPos, kWallP});
  return {{kStageInit, first, {}, {}}, {kStagePostStep, reads, {}, {}}};
}

namespace {

std::string snapshot_name(const char* set, std::size_t index) {
  char name[40];
  std::snprintf(name, sizeof(name), "vtk/%s_%05zu.vtp", set, index);
  return name;
}

}  // namespace

void VtkOutput::connect(const std::vector<Effect*>& all) {
  for (Effect* e : all)
    if (const auto* m = dynamic_cast<const MooringEdem*>(e)) lines_ = &m->lines();
}

void VtkOutput::init(SimState& st) {
  std::filesystem::create_directories(dir_ + "/vtk");
  write_vtp(dir_ + "/vtk/walls.vtp", st.wall.pos, {{"pressure", &st.wall.p}}, {});
  snapshot(st);
}

void VtkOutput::run(Stage, SimState& st) {
  if (st.t + 1e-12 >= next_) snapshot(st);
}

void VtkOutput::snapshot(SimState& st) {
  const std::string fluid = snapshot_name("fluid", fluid_.size());
  write_vtp(dir_ + "/" + fluid, st.fluid.pos,
            {{"pressure", &st.fluid.p}, {"density", &st.fluid.rho}}, {{"velocity", &st.fluid.vel}});
  fluid_.emplace_back(st.t, fluid);
  write_pvd(dir_ + "/fluid.pvd", fluid_);
  if (st.body.size() > 0) {
    const std::string body = snapshot_name("body", body_.size());
    write_vtp(dir_ + "/" + body, st.body.pos, {{"pressure", &st.body.p}}, {});
    body_.emplace_back(st.t, body);
    write_pvd(dir_ + "/body.pvd", body_);
  }
  if (lines_) {
    const std::string mooring = snapshot_name("mooring", mooring_.size());
    write_vtp(dir_ + "/" + mooring, lines_->x, {{"wet", &lines_->wet}}, {{"velocity", &lines_->v}});
    mooring_.emplace_back(st.t, mooring);
    write_pvd(dir_ + "/mooring.pvd", mooring_);
  }
  next_ = st.t + every_;
}

void VtkOutput::finish(SimState& st) {
  if (fluid_.empty() || fluid_.back().first < st.t) snapshot(st);
}

}  // namespace shelter
