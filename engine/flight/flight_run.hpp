#pragma once
/// One flight in progress (internal to engine/flight: `fly` and SharedRise use it). Its immutable
/// part (configuration, dynamics, time events) is built from the FlightConfig; all that
/// changes as it flies is one FlightRunState (Drake's System and Context), which can be copied out
/// after any step and into another flight of the same vehicle (SharedRise).
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "engine/flight/flight_config.hpp"
#include "engine/flight/flight_dynamics.hpp"
#include "engine/flight/flight_history.hpp"
#include "engine/flight/flight_result.hpp"
#include "engine/integrators/deferred_peak.hpp"
#include "engine/integrators/ode.hpp"
#include "engine/integrators/step_end_slopes.hpp"
#include "engine/integrators/step_maxima.hpp"

namespace theo::detail {

/// Time events in the order they are applied when simultaneous. (Thrust-curve breakpoints are
/// not events: nothing changes there, and steps cross them, BoosterStepCurve.)
/// A throttle change after a burnout at the same instant changes nothing.
enum class TimeEventKind : int {
  BoosterBurnout, Stage1Burnout, Stage2Ignition, Stage2Burnout, ThrottleChange, PitchEnd, PitchStart, TimeLimit,
};
struct TimeEvent {
  double t_s;
  TimeEventKind kind;
  /// The pitch event's index; for a ThrottleChange, throttle_change_index(stage, throttle).
  int index;
};
/// A ThrottleChange's index: core stage 1 or 2 goes to `throttle` (FlightMode::stage1_throttle's
/// numbering: 0 the stage's own, k + 1 its throttle_events[k]).
constexpr int throttle_change_index(int stage, int throttle) { return 2 * throttle + (stage - 1); }
constexpr int throttle_change_stage(int index) { return index % 2 + 1; }
constexpr int throttle_change_throttle(int index) { return index / 2; }

/// The witness functions. kPhase is the current phase's own: the pad balance (apparent weight minus
/// thrust) before lift-off, alpha while realigning with the velocity (FlightMode::realigning), else
/// the constant 1 (one slot for both, so a flight pays for no witness it does not need).
/// kThrottle, the located burn's armed throttle change (LocatedBurn), exists only in the flights
/// of a vehicle with a state-triggered throttle event: they integrate with kWitnessCountWithThrottle
/// witnesses, every other flight with kWitnessCount, so it costs them nothing.
enum Witness : int {
  kPhase = 0, kJettison = 1, kGroundImpact = 2, kAlphaCeiling = 3, kWitnessCount = 4,
  kThrottle = 4, kWitnessCountWithThrottle = 5,
};

/// A core stage whose burnout the flight locates (Vehicle::burnouts_known() false): a
/// state-throttled stage, or stage 2 after a state-throttled stage 1 (its ignition is stage 1's
/// burnout). Its mass flow is constant between throttle changes (thesis Eq. 4.6: the back-pressure
/// loss is in the thrust only), so the instant its propellant is spent follows in closed form from
/// the last change and is landed on as a time event is, exactly: the propellant spent is
/// the sum of each throttle's mass flow times the time it ran.
struct LocatedBurn {
  int stage = 0;                 ///< the burning core stage (1, 2) whose burnout is located; 0: none
  double since_s = 0.0;          ///< its ignition or last throttle change [s]
  double propellant_kg = 0.0;    ///< its propellant left at since_s [kg]
  double burnout_s = std::numeric_limits<double>::infinity();  ///< when that is spent at the flow now [s]
  std::size_t next_event = 0;    ///< its state-triggered throttle event armed now (the count: none)
  bool inside = false;           ///< event next_event holds (its end is armed), else its start is
};

/// The quantities whose maxima the flight reports, in StepMaxima order.
enum Extreme : int { kMaxQ = 0, kMaxAlpha = 1, kMaxQAlpha = 2, kMaxHeating = 3, kExtremeCount = 4 };

/// What the Mach-knot stops (FlightRun::mach_knot_stop) know at the current step start, kept for a
/// retried step, which starts there too (the cached point is a stage's by then), and the Mach
/// number at the step start before it in the same integration segment, from which they take the
/// Mach number's curvature. NaN where not known (an event changed the acceleration since).
struct MachTrack {
  double t_s = std::numeric_limits<double>::quiet_NaN();  ///< the step start [s] described below
  double mach = 0.0;               ///< M there [-]
  double rate_1_s = 0.0;           ///< dM/dt there [1/s]
  double curvature_1_s2 = 0.0;     ///< half d2M/dt2 from the step start before [1/s^2] (0: unknown)
  double kink_m_s3 = 0.0;          ///< |dM/dt| q A / m there: the kink J [m/s^3] of a unit slope change [1/Mach]
  double speed_m_s = 0.0;          ///< |v| there [m/s] (the velocity tolerance's scale)
  double abs_alpha_deg = 0.0;      ///< |alpha| there [deg] (a CL_alpha kink's scale)
  double previous_t_s = std::numeric_limits<double>::quiet_NaN();  ///< the step start before [s]
  double previous_mach = std::numeric_limits<double>::quiet_NaN();  ///< M there [-]
};

/// What evaluating the axial load factor inside an accepted step needs (a DeferredPeak candidate):
/// the step's dense output, and the mode and table cursors it was flown in.
struct AxialStep {
  ode::DenseStep<kStateSize> dense;
  FlightMode mode;
  FlightCursors cursors;
};

/// Closed-loop guidance's part of a flight's state (FlightConfig::guidance).
struct GuidanceRun {
  bool engaged = false;
  /// The next instant the law is re-solved [s] (before engagement with start = Time: the start);
  /// +infinity for none (open loop, not started by time, or the steering held to the cutoff).
  double next_cycle_s = std::numeric_limits<double>::infinity();
  UpfgTarget target;  ///< the cutoff state, re-aimed at the predicted cutoff point every cycle
  UpfgMemory memory;  ///< what the last cycle left for the next
};

/// Everything of one flight that changes as it flies. Two flights of one configuration in equal
/// states fly on identically, bit for bit: nothing else they hold changes.
struct FlightRunState {
  double t_s = 0.0;
  FlightStateVector y = FlightStateVector::Zero();
  FlightResult out;             ///< what is known so far (event times, lift-off, counts at the end)
  std::size_t next_event = 0;   ///< the first time event not applied yet
  bool done = false;            ///< the flight has ended (out.status says how)
  /// The state is at a step end inside an integration segment (SharedRise's pause), so the next
  /// segment continues it: no segment-start bookkeeping.
  bool inside_segment = false;
  /// The boosters' curves over the step being attempted (FlightRun::begin_step), which the
  /// right-hand side reads while the step's stages are evaluated; nullopt where it reads the curves.
  std::optional<BoosterStepCurve> step_boosters;
  FlightMode mode;
  FlightCursors cursors;
  FlightPoint cache;            ///< the point at (cache_t_s, cache_y) when cache_valid
  double cache_t_s = 0.0;
  ode::Vec<idx::fed_back> cache_y = ode::Vec<idx::fed_back>::Zero();  ///< the fed-back components of the cached point's state
  bool cache_valid = false;
  /// kinematic_rates of the cached point, when cache_rates_valid (the witness slopes and the
  /// extremum tracker both need them at each step end).
  KinematicRates cache_rates;
  bool cache_rates_valid = false;
  ode::StepperState<kStateSize> stepper;
  StepMaxima<kExtremeCount> extremes;
  /// The peak axial load factor (FlightRun::track_axial_acceleration; searched at the end of the
  /// flight, finish) and its end slopes: apart from `extremes`, whose end rates are in closed form.
  DeferredPeak<AxialStep> axial_peak;
  StepEndSlopes axial_slopes;
  bool below_alpha_ceiling = true;  ///< the alpha limit applies (changed only at the located crossing)
  MachTrack mach_track;
  GuidanceRun guidance;
  LocatedBurn burn;  ///< the stage burning now if its burnout is located (a state-throttled vehicle)
  /// Start of the current integration segment [s] and its full point, kept where the tracker
  /// evaluates that start afresh (after an event instant); NaN otherwise.
  double segment_start_t_s = std::numeric_limits<double>::quiet_NaN();
  FlightPoint segment_start;
  KinematicRates segment_start_rates;  ///< kinematic_rates of segment_start
  double next_sample_t_s = 0.0;
  /// HistoryEvent bits of the events applied since the last history row (written on the next one:
  /// the row after them); kept only while a history is recorded.
  int history_events = 0;
  /// The ECI (= Earth-fixed) position at t = 0 [m]: the history's downrange origin.
  Eigen::Vector3d start_r_m = Eigen::Vector3d::Zero();
  int mode_version = 0;            ///< counts discrete changes, so each instant is sampled once per mode
  int sampled_mode_version = -1;   ///< mode_version of the last sample
};

/// What a flight's vehicle fixes before it flies: the right-hand side's per-flight constants
/// (mostly the booster curve's segment lines: 60 % of a flight's set-up). Immutable; flights that
/// differ only in their pitch programs share one (SharedRise).
struct VehicleRun {
  explicit VehicleRun(const FlightConfig& c) : dynamics(c) {}
  const FlightDynamics dynamics;
};

/// One flight: its immutable parts (configuration, vehicle part, time events), its state
/// (FlightRunState) and the callbacks the integrator needs.
class FlightRun {
 public:
  /// `with_pitch_program = false` flies the configuration without its pitch events (vertical until
  /// burnout): the shared rise of flights that differ only in their pitch programs.
  FlightRun(const FlightConfig& c, FlightHistory* history, bool with_pitch_program = true);
  /// A flight of `c` with the vehicle part of another flight whose configuration equals `c` in
  /// everything but the pitch program (SharedRise; the dynamics never read the pitch program).
  FlightRun(const FlightConfig& c, std::shared_ptr<const VehicleRun> vehicle);

  /// The whole flight: start, fly on to the end, finish.
  FlightResult run();
  /// The state at t = 0 (on the pad, lift-off at ignition where thrust already exceeds weight).
  void start();
  /// Flies on from the current state. With `pause_after_step`, returns true after the next
  /// accepted step that ends inside an integration segment, the state then that step's end
  /// (flying on from there takes the steps it would have taken without the pause, bit for bit:
  /// ode::integrate_segment's pause). It also returns true on reaching time events at or after
  /// `pause_before_events_at_s` [s], before applying them (flying on applies them). Otherwise, and
  /// when the flight ends first, returns false at the end.
  bool fly_on(bool pause_after_step = false,
              double pause_before_events_at_s = std::numeric_limits<double>::infinity());
  /// The burnout record of the ended flight.
  FlightResult finish();

  const FlightRunState& state() const { return s_; }
  /// Continues from `s`, a state of a flight whose configuration equals this one's in everything
  /// but the pitch events, all of which start after s.t_s (SharedRise).
  void resume(const FlightRunState& s) { s_ = s; }
  const std::shared_ptr<const VehicleRun>& vehicle() const { return vehicle_; }

 private:
  FlightRun(const FlightConfig& c, std::shared_ptr<const VehicleRun> vehicle, FlightHistory* history,
            bool with_pitch_program);
  struct Rhs;  ///< the right-hand side the integrator calls (flight_segment.hpp)
  /// The K witness functions and their slopes the integrator calls (flight_segment.hpp).
  template <int K>
  struct Witnesses;
  /// One integration segment from the current state to `t_target` with K witnesses (fly_on).
  template <int K>
  ode::SegmentResult<K> fly_segment(double t_target, bool pause_after_step);
  /// The point at (t, y), cached: the integrator asks for each point several times (right-hand
  /// side, witnesses, extremes).
  const FlightPoint& point(double t, const FlightStateVector& y) {
    if (!cached(t, y)) {
      dyn_.evaluate(t, y, s_.mode, s_.cursors, s_.cache, s_.step_boosters ? &*s_.step_boosters : nullptr);
      s_.cache_t_s = t;
      s_.cache_y = y.head<idx::fed_back>();
      s_.cache_valid = true;
      s_.cache_rates_valid = false;
    }
    return s_.cache;
  }
  /// kinematic_rates of the cached point (the one `point` returned last), computed once per point.
  const KinematicRates& cache_rates() {
    if (!s_.cache_rates_valid) {
      s_.cache_rates = dyn_.kinematic_rates(s_.cache, s_.mode, s_.cursors);
      s_.cache_rates_valid = true;
    }
    return s_.cache_rates;
  }
  /// The point at (t, y) for a reader of what `evaluate_kinematics` fills only (witnesses after
  /// lift-off, the extremum search): the cached point if it is this one, else a kinematics-only
  /// evaluation into scratch_, which is not cached (the next right-hand side is elsewhere).
  const FlightPoint& kinematic_point(double t, const FlightStateVector& y) {
    if (cached(t, y)) return s_.cache;
    dyn_.evaluate_kinematics(t, y, s_.mode, s_.cursors, scratch_);
    return scratch_;
  }
  /// The cache holds the point at (t, y). A point depends on t and the fed-back components only
  /// (r, v, mass: the budget quadratures are never read), so only they are compared, bit for
  /// bit, as one OR of their XORs (a branch per component was 2.6 % of all instructions, a
  /// memcmp call 1.8 %); values equal but differently signed zeros only miss.
  bool cached(double t, const FlightStateVector& y) const {
    if (!(s_.cache_valid && t == s_.cache_t_s)) return false;
    std::uint64_t differing_bits = 0;
    for (int i = 0; i < idx::fed_back; ++i) {
      differing_bits |= std::bit_cast<std::uint64_t>(y[i]) ^ std::bit_cast<std::uint64_t>(s_.cache_y[i]);
    }
    return differing_bits == 0;
  }
  /// The right-hand side changed discontinuously: its rates are taken afresh (set_rates_changed),
  /// and the cached point and derivative are dropped.
  void set_mode_changed() {
    set_rates_changed();
    s_.axial_peak.break_continuity();
    s_.cache_valid = false;
    s_.stepper.derivative_valid = false;
  }
  /// Only the right-hand side's rates changed (a pitch rate, keeps_rhs_continuous): the derivative
  /// there (first-same-as-last) and the cached point stay valid to rounding (delta restarts from its
  /// own value, re-read through atan2), but every rate (the extremum tracker's one-sided start, the
  /// Mach-knot track, the cached point's kinematic rates) is taken afresh.
  void set_rates_changed() {
    ++s_.mode_version;
    s_.cache_rates_valid = false;
    s_.extremes.break_continuity();
    s_.mach_track = MachTrack{};
  }
  /// The time event leaves the right-hand side continuous at its instant (a pitch event that
  /// starts from the attitude flown, or ends into another pitch event), so the instant's events
  /// need not drop the derivative when all of them do and the flight pitches on after them.
  static bool keeps_rhs_continuous(const TimeEvent& e);
  /// The HistoryEvent bit of a time event just applied (0: none is marked).
  int history_event(const TimeEvent& e) const;
  /// The integrator's step [t0, t0 + h] is about to be evaluated (ode::begin_step): while the
  /// boosters burn, a step across a breakpoint of their curves reads their projection over it
  /// (BoosterStepCurve). Returns whether the right-hand side over the step is the flight's own.
  bool begin_step(double t0_s, double h_s);
  /// The integrator's stops (ode::integrate_segment): the first Mach-table knot in (t, t_limit) whose
  /// kink matters to a step of t_limit - t at relative tolerance `rtol`, predicted from the Mach
  /// number's rate at t and its curvature since the last step start (MachTrack); t_limit for none.
  double mach_knot_stop(double t, double t_limit, double rtol);
  std::vector<TimeEvent> time_events() const;
  /// The error weights before booster separation (`after_boosters` false) or from it on.
  ode::ErrorControl<kStateSize, idx::fed_back> error_control(bool after_boosters) const;
  void sample(double t, const FlightStateVector& y);
  StepMaxima<kExtremeCount>::Values limit_quantities(const FlightPoint& p) const;
  /// d/dt of limit_quantities at a point with kinematic rates `r`.
  StepMaxima<kExtremeCount>::Values limit_rates(const FlightPoint& p, const KinematicRates& r) const;
  void track_extremes(const ode::DenseStep<kStateSize>& d, const FlightStateVector& y_end);
  /// The peak axial load factor (axial_acceleration_g) over one accepted step.
  void track_axial_acceleration(const ode::DenseStep<kStateSize>& d, const FlightStateVector& y_end);
  /// The axial load factor at t inside a step flown in `mode` (a full evaluation with the boosters'
  /// curves themselves, off the cache, on a copy of the cursors).
  double axial_inside(const ode::DenseStep<kStateSize>& d, const FlightMode& mode, FlightCursors cursors, double t);
  /// The flight's own step: history rows and extremes.
  void on_step(const ode::DenseStep<kStateSize>& d);
  /// The witness functions at (t, y) (Witness order; kThrottle where K has it).
  template <int K>
  void witness(double t, const FlightStateVector& y, std::array<double, K>& g);
  /// kThrottle at a point with Mach number `mach` and dynamic pressure `q_pa` [Pa]: the armed
  /// change's level minus the quantity (start) or the quantity minus it (a q window's end), signed
  /// to fall through 0 as the change comes due; the constant 1 with none armed.
  double throttle_witness(double mach, double q_pa) const;
  /// Its rate at a full point [1/s in its units] (0 with none armed).
  double throttle_witness_rate(const FlightPoint& p);
  /// The located burn's throttle event armed now (nullptr: none).
  const ThrottleEvent* armed_throttle_event() const;
  /// Core stage `stage`'s burnout is located in flight (LocatedBurn), not a time event.
  bool burnout_located(int stage) const;
  /// Starts locating core stage `stage`'s burnout at its ignition now, and arms its throttle events.
  void begin_located_burn(int stage);
  /// The located burn's armed throttle change happens now: its event's level at a start, the
  /// stage's own throttle at an end (then the next event is armed); the burnout follows the flow.
  void apply_throttle_change();
  /// Applies the armed changes already due at an instant with Mach number `mach` and q `q_pa`
  /// [Pa] where a start is armed: a start already reached starts at once, and ends at once too if
  /// its end is reached as well (an event armed after the one before it ended, or at ignition).
  void apply_due_throttle_changes(double mach, double q_pa);
  /// The located burn's stage burns out now (and stage 2 ignites after stage 1); NaN pitch angles:
  /// apply() needs none for these events.
  void apply_located_burnout();
  /// At a located final burnout: ends the `until_burnout` pitch event if it flies (its end is the
  /// burnout, unknown when the events were laid out).
  void end_until_burnout_pitch();
  /// Witness k after lift-off from the altitude [m], the heating [W/m^2] and alpha [rad] it reads
  /// (the one formula of each, for `witness` and `witness_value`).
  double witness_in_flight(int k, double altitude_m, double heating_w_m2, double alpha_rad) const;
  /// Alpha [rad] (or its rate) as the realignment's witness: positive from its start, where
  /// alpha's sign is opposite the pitch rate's, through 0 where the body axis meets the velocity
  /// (state events are crossings from > 0 to <= 0).
  double realignment_witness(double alpha_rad) const { return s_.mode.pitch_rate_rad_s < 0.0 ? alpha_rad : -alpha_rad; }
  /// Witness k alone at (t, y), bit for bit `witness`'s g[k]: after lift-off, off the cached point,
  /// from the altitude or the heating only (FlightDynamics::altitude_m, heating_w_m2) instead of
  /// the whole kinematics, which locating an event or searching a dip would otherwise evaluate at
  /// every iterate.
  double witness_value(double t, const FlightStateVector& y, int k);
  /// Their rates dg/dt at (t, y) [1/s in g's units], NaN where none is defined (the pad balance),
  /// so that the integrator finds a crossing out and back inside one step (a heating dip below
  /// the jettison threshold, an apogee just above the alpha ceiling). The altitude's rate for the
  /// altitude witnesses and the heating's for the jettison come from the full point at (t, y):
  /// the cached one at every step end (the step's last evaluation), so they cost no evaluation.
  template <int K>
  void witness_slopes(double t, const FlightStateVector& y, std::array<double, K>& gdot);
  /// Applies the state event `event` located at the current state; false if it ends the flight.
  void apply_state_event(int event);
  /// Applies every time event at the current instant, in kind order, and ends the flight at final burnout.
  void apply_time_events();
  /// Engages closed-loop guidance if its start event has just happened (after an event instant).
  void engage_guidance_if_due();
  /// Takes the attitude over: the law's first solution, iterated at this instant until it settles
  /// (or the flight ends with the reason it cannot be guided).
  void engage_guidance();
  /// A guidance cycle at its instant: engagement with start = Time, else the law re-solved from
  /// the state (held from the first solution whose time to go is below terminal_s on).
  void guidance_cycle();
  /// The burn phases from now as the law models them (into `burns`; the count returned): the
  /// burning core stage at its throttle, with the propellant it has left, then stage 2 if it follows.
  std::size_t guidance_burns(std::array<GuidedBurn, 2>& burns);
  /// The target's radius over ECI position r [m]: the ellipsoid radius under r plus the target
  /// altitude (thesis §2.5.1: the burnout record's target, guidance's aim and its cutoff alike).
  double target_radius_m(const Eigen::Vector3d& r_m) const {
    return c_.planet.surface_radius_m(r_m, r_m.norm()) + c_.target.altitude_m;
  }
  /// Aims the target at target_radius_m(r_m) (the predicted cutoff point), at the circular speed
  /// there, flight-path angle 0 (TargetOrbit's success).
  void aim_guidance_target(const Eigen::Vector3d& r_m);
  /// The engine cuts off on the target speed: no core stage burns on, the flight ends here with
  /// guidance's cutoff recorded (the callers sample and mark the mode change).
  void cut_off();
  /// Flies the law's solution from now: the Guided attitude, a discontinuity of the right-hand side.
  void steer(const UpfgSteering& steering);
  /// Ends the flight: guidance failed for `why`.
  void end_guidance(GuidanceStatus why);
  /// The cutoff witness while guided: the target speed at the current radius's target (the circular
  /// speed at the ellipsoid radius under r plus the target altitude, as the success check takes
  /// it) minus |v|, positive until the target speed is reached.
  double cutoff_witness(const FlightStateVector& y) const;
  /// The propellant a guided flight that ran dry lacked [kg]: what closes its speed deficit to the
  /// cutoff's target speed at its burnout mass, m (exp(dv / v_e) - 1), at the final stage's vacuum
  /// exhaust velocity v_e (its mass flow's, at the throttle it ended at). The burnout state's
  /// altitude and flight-path angle are taken as they are: a first-order measure, continuous with
  /// the propellant left where the flight cuts off (0 at the boundary), which a reserve
  /// constraint and a Monte Carlo's quantiles read across both.
  double guidance_shortfall_kg(const FlightPoint& p) const;
  /// Its rate at a full point: -v_hat . a plus the target speed's change as the ellipsoid radius
  /// under the vehicle changes.
  double cutoff_witness_rate(const FlightPoint& p) const;
  /// `pitch_now_rad`: delta before the instant's events, `alpha_after_rad`: alpha a pitch event's
  /// end leaves (delta minus the relative flight-path angle), each NaN where no event needs it.
  void apply(const TimeEvent& e, double pitch_now_rad, double alpha_after_rad);

  const FlightConfig& c_;
  const std::shared_ptr<const VehicleRun> vehicle_;
  const FlightDynamics& dyn_;                ///< vehicle_->dynamics
  FlightHistory* history_;
  /// Primary first, in time order; an `until_burnout` event ends at this vehicle's final burnout.
  const std::vector<PitchEvent> pitch_events_;
  const std::vector<TimeEvent> events_;  ///< sorted by time, then kind, then index
  /// Some core stage's burnout is located (a state-triggered throttle event): kThrottle is a witness.
  const bool located_burnouts_;
  const ode::ErrorControl<kStateSize, idx::fed_back> ec_;  ///< the budget quadratures ride along uncontrolled
  /// From booster separation on (IntegratorOptions::relative_tolerance_after_boosters).
  const ode::ErrorControl<kStateSize, idx::fed_back> ec_after_boosters_;
  FlightRunState s_;
  FlightPoint scratch_;  ///< off-cache kinematics-only evaluations (kinematic_point)
  FlightPoint axial_scratch_;  ///< off-cache full evaluations of the axial load factor
};

}  // namespace theo::detail
