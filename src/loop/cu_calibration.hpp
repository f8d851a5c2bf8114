#pragma once
// `liq calibrate` (issue 14, item 4): the free micro-parameters fitted to a measured monotonic
// CU test's outcomes (initial modulus, peak q), the forward model being an ensemble of DEM
// replicas at the test's state (its sigma'_3c and Dr) run through ensemble::run_study.
//
// Common random numbers: every trial point starts from the study's seeds (which do not depend
// on the contact parameters), and the DEM density limits that turn Dr into a void ratio are
// frozen during a fit (specimen.density_limits, at its start point), so every trial prepares
// its packing to the same void ratio. A parameter the preparation does not use (the sliding
// friction, replaced there by mu_prep) then shears the very same packings; one it uses (a
// stiffness, the rolling friction) prepares its own from the same seeds, and its slopes carry
// that packing noise. With freeze_preparation the preparation's sliding and rolling law is
// frozen too (specimen.preparation_contact) and every trial shears one packing: exact common
// random numbers, but the fit then describes that packing, not the material as shipped (the
// rolling friction's effect through the preparation, a looser packing at one Dr, can have the
// other sign). At each solution the material is run as shipped (its own preparation, its own
// limits measured); when a prediction moved by more than its target's sigma the fit is repeated
// from the solution, frozen there (at most max_rounds fits; then `inconsistent`).
//
// Collective over comm: every rank runs the same fit on the same predictions (rank 0 reads the
// replicas and broadcasts their means), so the ensemble's replicas spread over all ranks.
#include <mpi.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "loop/calibration.hpp"
#include "loop/response_surface.hpp"

namespace liq::loop {

struct CuCalibrationRequest {
  std::string measured, study, output = "calibration.h5";
  std::string test;                   // the measured test's id ("" = its only lab monotonic_cu test)
  std::vector<std::string> targets;   // outcome names ("" = peak_q and initial_modulus, where given)
  std::vector<FreeParameter> free;    // replica config keys with their priors and start points
  std::vector<std::string> fixed;     // `key=value` for every trial (after the study's own)
  double default_cv = 0.10;           // a target's sd / value where the data set gives none
  // The DEM relative density that stands for the lab's (none: the lab's Dr itself). Dr is
  // measured against each material's own density limits, and spheres at the lab's Dr 0.3 sit
  // on the flow/dilation boundary, where packings split between flow and strong dilation and
  // no ensemble mean is calibratable (README); a declared, denser DEM state is then the
  // calibration's choice, recorded in its outputs.
  std::optional<double> dem_relative_density;
  CalibrationOptions fit;
  // "lm": the trust-region fit (calibration.hpp), for a model smooth in its parameters (a
  // friction that shears one packing); "surface": the response-surface fit
  // (response_surface.hpp), for one that is not (a stiffness that re-prepares the packings).
  std::string method = "lm";
  double surface_span = 0.25;         // the design's half-span, in prior widths
  std::vector<std::string> surface_curved;  // free keys along which the surface has a square term
  long max_rounds = 3;                // fits with re-measured density limits
  long scan_points = 0;               // >= 5: the objective along each free direction at the solution
  double scan_span = 0.2;             // the scan's half-span, in prior widths
  long check_particles = 0;           // > 0: the solution run again at this periodic size
  bool freeze_preparation = false;    // also freeze the preparation's sliding and rolling law
  bool resume = false, quiet = false;
  double watchdog = 1800;             // s, per replica (ensemble settings)
  std::string command_line;           // recorded in the outputs
};

struct TargetRecord {
  std::string name, unit;
  double measured = 0, sigma = 0;
  std::string sigma_source;  // "data set" or "default cv 0.1"
  std::string provenance;
};

struct LimitsRound {
  std::vector<double> parameters;                // where the limits were measured
  std::vector<std::pair<double, double>> table;  // [mu_prep, e]
  double e_target = 0;                           // the test's Dr as a void ratio
};

struct ScanPoint {
  long parameter = 0;  // index into free
  std::vector<double> parameters, value, se;
  double chi2 = 0;
};

struct SizeCheck {
  long particles = 0;
  std::vector<double> value, se;        // per target, at the second size
  std::vector<double> ratio, lo, hi;    // fit size / second size, 95% CI (independent ensembles)
  long replicas = 0;
};

struct CuCalibrationOutcome {
  // inconsistent: fitted, but the material as shipped disagreed with the fit after max_rounds
  enum class Ended { fitted, refused, stopped, failed, inconsistent };
  Ended ended = Ended::fitted;
  std::string message;  // refused / failed / stopped: why
  CalibrationResult fit;                 // the last round's
  std::vector<TargetRecord> targets;
  std::vector<LimitsRound> rounds;          // frozen for each fit
  std::vector<LimitsRound> shipped_limits;  // measured at each fit's solution (the as-shipped check)
  std::string after_fit;                    // why the scan or the size check is missing ("" = none)
  bool limits_consistent = false;  // the solution as shipped agrees with the frozen fit
  std::vector<double> se_after;          // per target: the model's se at the solution (frozen)
  std::vector<double> own_value, own_se; // per target: the solution prepared as shipped
  std::vector<ScanPoint> scan;
  std::vector<std::vector<double>> scan_roughness;  // [parameter][target]: rms off a quadratic / mean se
  SizeCheck size_check;
  long replicas_per_point = 0;
  // The test's Dr and the replicas' (the declared DEM density, else the lab's; -1: the test has no Dr).
  double lab_relative_density = -1, dem_relative_density = -1;
  std::string material_file;             // written beside the HDF5 record (rank 0)
  std::vector<Trial> trials;             // every round's, in order
  std::vector<long> trial_round;
};

CuCalibrationOutcome run_cu_calibration(const CuCalibrationRequest& request, MPI_Comm comm);

// "KEY=LO:HI" or "KEY=LO:HI:START" (START defaults to the middle).
FreeParameter parse_free_parameter(const std::string& text);

}  // namespace liq::loop
