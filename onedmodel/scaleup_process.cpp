#include "onedmodel/scaleup_process.hpp"

namespace tsesim::oned {

ProcessRun::ProcessRun(ScrewConfig cfg, const ElementLibrary& lib)
    : cfg_(std::move(cfg)),
      library_(lib.file),
      screw_(build_screw(cfg_, lib)),
      sim_(screw_, cfg_.material, cfg_.die, cfg_.numerics),
      result_(sim_.run({Phase{cfg_.op}})),
      profiles_(evaluate_profiles(sim_.model(), result_.fill)),
      analysis_(analyse_steady(sim_.model())) {}

const Rtd& ProcessRun::rtd() {
  if (!rtd_) rtd_ = std::make_unique<Rtd>(residence_time_distribution(sim_.model(), result_.fill));
  return *rtd_;
}

RunOutcome ProcessRun::outcome() {
  return {cfg_, library_, sim_.model(), result_, profiles_, analysis_, rtd()};
}

}  // namespace tsesim::oned
