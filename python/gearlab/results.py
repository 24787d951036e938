"""The typed results of every analysis kind, one class per kind and per object of the results
schema, written by python/gen_results.py from schema/gearlab.results.schema.json (do not edit).

``report[id]`` is an instance of its kind's class (``CampbellResult`` for a ``campbell``
analysis); each field is a property documented with the schema's description, its units included;
numeric lists are NumPy arrays, lists of objects :class:`gearlab.Records` of their classes.
``report.result(id, gearlab.results.CampbellResult)`` gives the same instance typed for editors.
"""

from __future__ import annotations

from typing import Any, Literal, Optional

import numpy as np

from . import Records, Result


class Alike(Result):
    """Two modes that look alike."""

    @property
    def a(self) -> int:
        """The first mode."""
        return self._field('a')

    @property
    def b(self) -> int:
        """The second."""
        return self._field('b')

    @property
    def mac(self) -> float:
        """Their MAC."""
        return self._field('mac')


class Amplitude(Result):
    """One coordinate and harmonic after the transient."""

    @property
    def coordinate(self) -> str:
        """`body.dir`."""
        return self._field('coordinate')

    @property
    def harmonic(self) -> int:
        """The harmonic."""
        return self._field('harmonic')

    @property
    def steady_state_m(self) -> float:
        """Exact steady amplitude, m."""
        return self._field('steady_state_m')

    @property
    def time_domain_m(self) -> Optional[float]:
        """Fitted time-domain amplitude, m (null where a growing mode moves the coordinate)."""
        return self._field('time_domain_m')

    @property
    def difference_percent(self) -> Optional[float]:
        """(time domain − steady state)/steady state, %."""
        return self._field('difference_percent')

    @property
    def diverges(self) -> bool:
        """Whether a growing mode moves the coordinate."""
        return self._field('diverges')


class AnyMode(Result):
    """The probability that a harmonic meets any mode."""

    @property
    def harmonic(self) -> str:
        """The harmonic."""
        return self._field('harmonic')

    @property
    def probability(self) -> Optional[float]:
        """The fraction of cases."""
        return self._field('probability')


class Band(Result):
    """The dominant component of one band."""

    @property
    def band(self) -> str:
        """Its name."""
        return self._field('band')

    @property
    def from_hz(self) -> float:
        """Low edge, Hz."""
        return self._field('from_hz')

    @property
    def to_hz(self) -> float:
        """High edge, Hz."""
        return self._field('to_hz')

    @property
    def dominant_component(self) -> int:
        """The dominant component (1-based)."""
        return self._field('dominant_component')

    @property
    def share(self) -> float:
        """Its share of the summed eigenvalues."""
        return self._field('share')

    @property
    def channel(self) -> str:
        """The channel carrying most of its power."""
        return self._field('channel')

    @property
    def mean_virtual_coherence(self) -> float:
        """Their mean virtual coherence."""
        return self._field('mean_virtual_coherence')

    @property
    def peak_hz(self) -> float:
        """Where the component peaks, Hz."""
        return self._field('peak_hz')


class BandFit(Result):
    """The circle fit of one band."""

    @property
    def band(self) -> str:
        """The band's name."""
        return self._field('band')

    @property
    def natural_frequency_hz(self) -> float:
        """Natural frequency, Hz."""
        return self._field('natural_frequency_hz')

    @property
    def loss_factor(self) -> float:
        """Loss factor η."""
        return self._field('loss_factor')

    @property
    def modal_diameter(self) -> float:
        """The circle's diameter, m/N."""
        return self._field('modal_diameter')

    @property
    def phase_deg(self) -> float:
        """The phase of the resonance point seen from the centre, degrees."""
        return self._field('phase_deg')

    @property
    def modal_constant(self) -> float:
        """Modal constant A = D·ω_r²·η, 1/kg."""
        return self._field('modal_constant')

    @property
    def band_hz(self) -> np.ndarray:
        """The band, Hz."""
        return self._field('band_hz')

    @property
    def circle_centre(self) -> np.ndarray:
        """The circle's centre [Re, Im], m/N."""
        return self._field('circle_centre')

    @property
    def circle_radius(self) -> float:
        """The circle's radius, m/N."""
        return self._field('circle_radius')

    @property
    def receptance_real(self) -> np.ndarray:
        """The band's receptance, real part, m/N."""
        return self._field('receptance_real')

    @property
    def receptance_imag(self) -> np.ndarray:
        """The band's receptance, imaginary part, m/N."""
        return self._field('receptance_imag')


class Branch(Result):
    """One tracked branch."""

    @property
    def type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Its Lin & Parker type at the first speed."""
        return self._field('type')

    @property
    def frequency_hz_at_start(self) -> Optional[float]:
        """Its frequency at the first speed, Hz."""
        return self._field('frequency_hz_at_start')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Its frequency at each speed, Hz."""
        return self._field('frequencies_hz')


class Branch2(Result):
    """One branch."""

    @property
    def type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Its type at the first speed."""
        return self._field('type')

    @property
    def stage(self) -> Optional[str]:
        """The stage a confined branch lives in."""
        return self._field('stage')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Its frequency at each speed, Hz."""
        return self._field('frequencies_hz')


class Candidate(Result):
    """One candidate set of actuators."""

    @property
    def actuators(self) -> list[str]:
        """Its actuators (`body.dir`)."""
        return self._field('actuators')

    @property
    def gains(self) -> "GainsResult2":
        """The selected gains."""
        return self._field('gains', GainsResult2, 'one')

    @property
    def stable(self) -> bool:
        """Whether the closed loop is stable."""
        return self._field('stable')

    @property
    def total_active_power(self) -> float:
        """∫ Σ |P_active| dω, W·rad/s."""
        return self._field('total_active_power')

    @property
    def peak_force_n(self) -> float:
        """The largest control force, N."""
        return self._field('peak_force_n')

    @property
    def integrated_mean_square_force(self) -> float:
        """∫ Σ mean-square force dω, N²·rad/s."""
        return self._field('integrated_mean_square_force')

    @property
    def solutions_found(self) -> int:
        """Gain sets that assign the poles."""
        return self._field('solutions_found')

    @property
    def active_power_w(self) -> np.ndarray:
        """Σ |P_active| at each frequency, W."""
        return self._field('active_power_w')


class Case(Result):
    """Pole placement at one speed."""

    @property
    def frame(self) -> Literal["fixed", "rotating"]:
        """The frame of the equations."""
        return self._field('frame')

    @property
    def speed_rpm(self) -> float:
        """Carrier speed, rpm."""
        return self._field('speed_rpm')

    @property
    def actuators(self) -> list[str]:
        """The actuated coordinates."""
        return self._field('actuators')

    @property
    def gains(self) -> "GainsResult":
        """The chosen gains."""
        return self._field('gains', GainsResult, 'one')

    @property
    def selection(self) -> str:
        """How they were chosen."""
        return self._field('selection')

    @property
    def assigned_poles(self) -> np.ndarray:
        """Assigned poles [Re 1/s, Im rad/s]."""
        return self._field('assigned_poles')

    @property
    def achieved_poles(self) -> np.ndarray:
        """The closed-loop pole nearest each assigned one."""
        return self._field('achieved_poles')

    @property
    def closed_loop_poles(self) -> np.ndarray:
        """Every closed-loop pole."""
        return self._field('closed_loop_poles')

    @property
    def open_loop_poles(self) -> np.ndarray:
        """Every open-loop pole."""
        return self._field('open_loop_poles')

    @property
    def stable(self) -> bool:
        """Whether the closed loop is stable."""
        return self._field('stable')

    @property
    def moved_poles(self) -> "Records[MovedPole]":
        """Open-loop poles the control moved, with where they went."""
        return self._field('moved_poles', MovedPole, 'many')

    @property
    def other_solutions(self) -> "Records[OtherSolution]":
        """The other real solutions found."""
        return self._field('other_solutions', OtherSolution, 'many')

    @property
    def starts_tried(self) -> int:
        """Starting points tried."""
        return self._field('starts_tried')

    @property
    def effort(self) -> Optional["EffortResult"]:
        """Control effort (with `frequency_rad_s` and `excitation`)."""
        return self._field('effort', EffortResult, 'one')


class ChannelCut(Result):
    """One channel's order cut."""

    @property
    def channel(self) -> str:
        """Channel."""
        return self._field('channel')

    @property
    def amplitude(self) -> np.ndarray:
        """Amplitude at each block, m/s²."""
        return self._field('amplitude')

    @property
    def peaks(self) -> "Records[Peak]":
        """Its resonance peaks."""
        return self._field('peaks', Peak, 'many')


class ChannelFit(Result):
    """The LSFD fit of one FRF."""

    @property
    def channel(self) -> str:
        """The response channel."""
        return self._field('channel')

    @property
    def reference(self) -> str:
        """The reference."""
        return self._field('reference')

    @property
    def coordinate(self) -> Optional[str]:
        """The model coordinate it measures, if given."""
        return self._field('coordinate')

    @property
    def lower_residual(self) -> float:
        """The lower residual LR of the term LR/(iω)², N⁻¹·m·s⁻² (the modes below the band, rigid-body ones)."""
        return self._field('lower_residual')

    @property
    def upper_residual(self) -> float:
        """The upper residual UR (the modes above the band), m/N."""
        return self._field('upper_residual')

    @property
    def fit_error_percent(self) -> float:
        """‖synthesised − measured‖ / ‖measured‖ over the band, %."""
        return self._field('fit_error_percent')

    @property
    def measured_db(self) -> np.ndarray:
        """Measured magnitude, dB re 1 m/N."""
        return self._field('measured_db')

    @property
    def synthesised_db(self) -> np.ndarray:
        """Synthesised magnitude, dB re 1 m/N."""
        return self._field('synthesised_db')

    @property
    def measured_phase_deg(self) -> np.ndarray:
        """Measured phase, degrees."""
        return self._field('measured_phase_deg')

    @property
    def synthesised_phase_deg(self) -> np.ndarray:
        """Synthesised phase, degrees."""
        return self._field('synthesised_phase_deg')


class Checks(Result):
    """Tooth-count, assembly and phasing checks."""

    @property
    def ring_equals_sun_plus_two_planets(self) -> bool:
        """Z_ring = Z_sun + 2·Z_planet."""
        return self._field('ring_equals_sun_plus_two_planets')

    @property
    def equal_spacing_assembly(self) -> bool:
        """Every planet can be assembled at its angle."""
        return self._field('equal_spacing_assembly')

    @property
    def assembles(self) -> list[bool]:
        """Whether each planet can be assembled at its angle."""
        return self._field('assembles')

    @property
    def planets_in_phase(self) -> bool:
        """Whether the planets mesh in phase."""
        return self._field('planets_in_phase')

    @property
    def mesh_phase_ring(self) -> np.ndarray:
        """Each planet's ring-mesh lead over planet 1, cycles."""
        return self._field('mesh_phase_ring')

    @property
    def mesh_phase_sun(self) -> np.ndarray:
        """Each planet's sun-mesh lead over planet 1, cycles."""
        return self._field('mesh_phase_sun')

    @property
    def equally_spaced(self) -> bool:
        """Whether the planets are equally spaced."""
        return self._field('equally_spaced')

    @property
    def ring_mesh_sense(self) -> float:
        """The sign of Ω_c − Ω_r: the ring meshes lead (+1) or lag (−1)."""
        return self._field('ring_mesh_sense')

    @property
    def sun_mesh_sense(self) -> float:
        """The sign of Ω_c − Ω_s: the sun meshes lead (+1) or lag (−1)."""
        return self._field('sun_mesh_sense')


class ComparedMode(Result):
    """One fixed-frame mode and its rotating-frame branch."""

    @property
    def type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Its Lin & Parker type."""
        return self._field('type')

    @property
    def fixed_hz(self) -> Optional[float]:
        """Its fixed-frame natural frequency, Hz."""
        return self._field('fixed_hz')

    @property
    def rotating(self) -> "Records[RotatingFrequency]":
        """Its rotating-frame frequency at each speed."""
        return self._field('rotating', RotatingFrequency, 'many')


class ContactRatios(Result):
    """Contact ratios."""

    @property
    def sun_planet(self) -> float:
        """Sun–planet."""
        return self._field('sun_planet')

    @property
    def ring_planet(self) -> float:
        """Ring–planet."""
        return self._field('ring_planet')


class Coverage(Result):
    """Which teeth a planet's windowed average covers."""

    @property
    def teeth_at_window_centre(self) -> int:
        """Teeth met at the window's centre, Z_p / gcd(Z_r, Z_p)."""
        return self._field('teeth_at_window_centre')

    @property
    def teeth_swept_per_pass(self) -> float:
        """Teeth swept through the mesh while the planet is in the window, Z_r·W/2π."""
        return self._field('teeth_swept_per_pass')

    @property
    def every_tooth(self) -> bool:
        """Whether the passes cover every tooth."""
        return self._field('every_tooth')


class CriticalSpeedSummary(Result):
    """With `kind: campbell`: where one excitation line crosses one tracked branch in the operating range."""

    @property
    def grid(self) -> Optional[Result]:
        """The grid combination (with grid axes)."""
        return self._field('grid')

    @property
    def mode(self) -> str:
        """The tracked branch (type and order at the first swept speed)."""
        return self._field('mode')

    @property
    def harmonic(self) -> str:
        """The excitation."""
        return self._field('harmonic')

    @property
    def samples(self) -> int:
        """Cases in which the line crosses the branch inside the operating range."""
        return self._field('samples')

    @property
    def probability(self) -> Optional[float]:
        """Their fraction of the cases."""
        return self._field('probability')

    @property
    def q05_rpm(self) -> Optional[float]:
        """5 % quantile of the critical speed (the first crossing in the range), rpm."""
        return self._field('q05_rpm')

    @property
    def q50_rpm(self) -> Optional[float]:
        """Median, rpm."""
        return self._field('q50_rpm')

    @property
    def q95_rpm(self) -> Optional[float]:
        """95 % quantile, rpm."""
        return self._field('q95_rpm')

    @property
    def min_rpm(self) -> Optional[float]:
        """Lowest, rpm."""
        return self._field('min_rpm')

    @property
    def max_rpm(self) -> Optional[float]:
        """Highest, rpm."""
        return self._field('max_rpm')


class Crossing(Result):
    """An excitation line crossing a branch."""

    @property
    def excitation(self) -> str:
        """The line's name, e.g. `2× mesh (Z_ring = 100)`."""
        return self._field('excitation')

    @property
    def branch(self) -> int:
        """The branch (0-based)."""
        return self._field('branch')

    @property
    def speed_rpm(self) -> float:
        """The critical speed, rpm."""
        return self._field('speed_rpm')

    @property
    def frequency_hz(self) -> float:
        """The frequency there, Hz."""
        return self._field('frequency_hz')

    @property
    def excitable(self) -> Optional[bool]:
        """Whether the planet phasing lets this mesh harmonic excite the branch's mode family at all
(`kinematics::phasing_rule`); null for carrier orders and where the rule does not apply (unequally
spaced planets, planets that cannot be assembled equally spaced, no teeth)."""
        return self._field('excitable')

    @property
    def in_operating_range(self) -> Optional[bool]:
        """Whether it lies in the operating speed range (null without one)."""
        return self._field('in_operating_range')


class Crossing2(Result):
    """A crossing of an order with a model natural frequency."""

    @property
    def order(self) -> str:
        """The order's name."""
        return self._field('order')

    @property
    def mode(self) -> int:
        """Model mode (elastic, by frequency)."""
        return self._field('mode')

    @property
    def mode_hz(self) -> float:
        """Its natural frequency, Hz."""
        return self._field('mode_hz')

    @property
    def type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Its type."""
        return self._field('type')

    @property
    def predicted_rpm(self) -> float:
        """Where the order crosses it, rpm."""
        return self._field('predicted_rpm')

    @property
    def excited(self) -> bool:
        """Whether the order can excite the mode (the planet-phasing rule for a mesh harmonic)."""
        return self._field('excited')

    @property
    def measured_rpm(self) -> Optional[float]:
        """The nearest peak of the order cut (combined or of one channel) within 5 %, rpm."""
        return self._field('measured_rpm')

    @property
    def seen_in(self) -> Optional[str]:
        """Where that peak is: a channel, or `all channels` (the combined cut)."""
        return self._field('seen_in')

    @property
    def difference_percent(self) -> Optional[float]:
        """(measured − predicted)/predicted, %."""
        return self._field('difference_percent')


class Crossing3(Result):
    """Where an excitation line crosses a branch."""

    @property
    def excitation(self) -> str:
        """The line's name."""
        return self._field('excitation')

    @property
    def branch(self) -> int:
        """The branch (0-based)."""
        return self._field('branch')

    @property
    def speed_rpm(self) -> float:
        """Input speed, rpm."""
        return self._field('speed_rpm')

    @property
    def frequency_hz(self) -> float:
        """Frequency, Hz."""
        return self._field('frequency_hz')

    @property
    def in_operating_range(self) -> Optional[bool]:
        """Whether it lies in the operating range (null without one)."""
        return self._field('in_operating_range')


class Curve(Result):
    """One receptance."""

    @property
    def label(self) -> str:
        """`response / excitation` coordinates (one label for a point receptance)."""
        return self._field('label')

    @property
    def speeds(self) -> "Records[CurveAtSpeed]":
        """At each speed."""
        return self._field('speeds', CurveAtSpeed, 'many')


class Curve2(Result):
    """ε over the grid."""

    @property
    def objective(self) -> np.ndarray:
        """ε with every measured frequency (null where the model cannot be solved)."""
        return self._field('objective')

    @property
    def subsets(self) -> "Records[Subset]":
        """ε with each subset of measured frequencies."""
        return self._field('subsets', Subset, 'many')


class CurveAtSpeed(Result):
    """One receptance at one speed."""

    @property
    def speed_rpm(self) -> float:
        """Carrier speed, rpm."""
        return self._field('speed_rpm')

    @property
    def peaks_hz(self) -> np.ndarray:
        """Peak frequencies, Hz."""
        return self._field('peaks_hz')

    @property
    def peaks_db(self) -> np.ndarray:
        """Peak magnitudes, dB re 1 m/N."""
        return self._field('peaks_db')

    @property
    def magnitude_db(self) -> np.ndarray:
        """Magnitude at each frequency, dB re 1 m/N."""
        return self._field('magnitude_db')

    @property
    def phase_deg(self) -> np.ndarray:
        """Phase at each frequency, degrees."""
        return self._field('phase_deg')


class DecadeGrid(Result):
    """The best power of ten."""

    @property
    def value(self) -> float:
        """The value."""
        return self._field('value')

    @property
    def objective(self) -> Optional[float]:
        """ε there."""
        return self._field('objective')


class Derivative(Result):
    """df/dp of one mode."""

    @property
    def parameter(self) -> str:
        """The parameter path."""
        return self._field('parameter')

    @property
    def mode(self) -> int:
        """Mode number."""
        return self._field('mode')

    @property
    def frequency_hz(self) -> float:
        """Its frequency, Hz."""
        return self._field('frequency_hz')

    @property
    def dfdp(self) -> float:
        """Analytic df/dp, Hz per parameter unit."""
        return self._field('dfdp')

    @property
    def dfdp_finite_difference(self) -> float:
        """Central finite difference, Hz per parameter unit."""
        return self._field('dfdp_finite_difference')

    @property
    def normalised(self) -> Optional[float]:
        """(p/f)·df/dp (null for a rigid-body mode)."""
        return self._field('normalised')


class DiagramPole(Result):
    """One pole of the stabilisation diagram."""

    @property
    def order(self) -> int:
        """Model order."""
        return self._field('order')

    @property
    def frequency_hz(self) -> float:
        """Natural frequency, Hz."""
        return self._field('frequency_hz')

    @property
    def damping_ratio(self) -> float:
        """Damping ratio."""
        return self._field('damping_ratio')

    @property
    def status(self) -> Literal["new", "frequency", "damping", "vector", "stable"]:
        """Against the order below."""
        return self._field('status')

    @property
    def stable_orders(self) -> int:
        """Successive orders (this one included) over which the pole has been stable."""
        return self._field('stable_orders')


class Diameters(Result):
    """A gear's diameters, mm."""

    @property
    def gear(self) -> str:
        """Which gear."""
        return self._field('gear')

    @property
    def pitch(self) -> float:
        """Pitch."""
        return self._field('pitch')

    @property
    def tip(self) -> float:
        """Tip."""
        return self._field('tip')

    @property
    def root(self) -> float:
        """Root."""
        return self._field('root')

    @property
    def base(self) -> float:
        """Base."""
        return self._field('base')


class EffortAtPole(Result):
    """Effort at one assigned pole's frequency, per actuator."""

    @property
    def frequency_rad_s(self) -> float:
        """|Im(pole)|, rad/s."""
        return self._field('frequency_rad_s')

    @property
    def force_n(self) -> np.ndarray:
        """|u|, N."""
        return self._field('force_n')

    @property
    def mean_square_force(self) -> np.ndarray:
        """Mean-square force, N²."""
        return self._field('mean_square_force')

    @property
    def active_power(self) -> np.ndarray:
        """Active power, W."""
        return self._field('active_power')

    @property
    def reactive_power(self) -> np.ndarray:
        """Reactive power, W."""
        return self._field('reactive_power')

    @property
    def open_loop_displacement_m(self) -> np.ndarray:
        """|y| open loop, m."""
        return self._field('open_loop_displacement_m')

    @property
    def closed_loop_displacement_m(self) -> np.ndarray:
        """|y| closed loop, m."""
        return self._field('closed_loop_displacement_m')


class EffortResult(Result):
    """Control effort over frequency, per actuator."""

    @property
    def fixed_frame_actuators(self) -> "Records[FixedFrameActuators]":
        """Fixed-frame forces of x/y actuator pairs (rotating frame at speed)."""
        return self._field('fixed_frame_actuators', FixedFrameActuators, 'many')

    @property
    def excitation(self) -> str:
        """The excitation in words."""
        return self._field('excitation')

    @property
    def per_unit_force_n(self) -> float:
        """The force that normalises |u| (k·E for a transmission error), N."""
        return self._field('per_unit_force_n')

    @property
    def frequencies_rad_s(self) -> np.ndarray:
        """Frequencies, rad/s."""
        return self._field('frequencies_rad_s')

    @property
    def open_loop_displacement_m(self) -> np.ndarray:
        """|y| open loop per actuator and frequency, m."""
        return self._field('open_loop_displacement_m')

    @property
    def closed_loop_displacement_m(self) -> np.ndarray:
        """|y| closed loop, m."""
        return self._field('closed_loop_displacement_m')

    @property
    def force_n(self) -> np.ndarray:
        """|u|, N."""
        return self._field('force_n')

    @property
    def mean_square_force(self) -> np.ndarray:
        """Mean-square force, N²."""
        return self._field('mean_square_force')

    @property
    def active_power(self) -> np.ndarray:
        """Active power, W."""
        return self._field('active_power')

    @property
    def reactive_power(self) -> np.ndarray:
        """Reactive power, W."""
        return self._field('reactive_power')

    @property
    def at_assigned_poles(self) -> "Records[EffortAtPole]":
        """At the assigned poles' frequencies."""
        return self._field('at_assigned_poles', EffortAtPole, 'many')


class Evaluated(Result):
    """The pairing at one parameter value."""

    @property
    def value(self) -> float:
        """The first parameter's value."""
        return self._field('value')

    @property
    def objective(self) -> float:
        """ε there."""
        return self._field('objective')

    @property
    def predicted_hz(self) -> np.ndarray:
        """Predicted partners, Hz."""
        return self._field('predicted_hz')

    @property
    def measured_hz(self) -> np.ndarray:
        """The measured frequencies, Hz."""
        return self._field('measured_hz')

    @property
    def modes(self) -> np.ndarray:
        """The predicted modes' numbers."""
        return self._field('modes')


class ExampleRecord(Result):
    """The first averaged record as recorded (before the windows), for the figure of time histories."""

    @property
    def record(self) -> int:
        """Its number in `records` (1-based)."""
        return self._field('record')

    @property
    def time_s(self) -> np.ndarray:
        """Time from the record's start, s."""
        return self._field('time_s')

    @property
    def force_n(self) -> np.ndarray:
        """The first reference, N."""
        return self._field('force_n')

    @property
    def response(self) -> str:
        """The first response's name."""
        return self._field('response')

    @property
    def response_values(self) -> np.ndarray:
        """The first response, in what it measures (m, m/s or m/s²)."""
        return self._field('response_values')


class Excitation(Result):
    """One excitation: a stage's mesh (or its two meshes of one frequency) at one harmonic."""

    @property
    def name(self) -> str:
        """`low_speed planet meshes ×1`."""
        return self._field('name')

    @property
    def stage(self) -> str:
        """Its stage."""
        return self._field('stage')

    @property
    def mesh(self) -> str:
        """`planet meshes`, `sun–planet mesh`, `wheel–pinion mesh`."""
        return self._field('mesh')

    @property
    def harmonic(self) -> int:
        """The harmonic h."""
        return self._field('harmonic')

    @property
    def hz_per_rpm(self) -> float:
        """Its frequency per input rpm, Hz/rpm."""
        return self._field('hz_per_rpm')

    @property
    def frequency_hz(self) -> np.ndarray:
        """Its frequency at each speed, Hz."""
        return self._field('frequency_hz')


class ExcitationLine(Result):
    """An excitation line f = order × f_carrier."""

    @property
    def name(self) -> str:
        """Its name."""
        return self._field('name')

    @property
    def carrier_order(self) -> float:
        """Its order in carrier rotations."""
        return self._field('carrier_order')


class FaultFrequency(Result):
    """A characteristic frequency of a planetary gear with the ring fixed, at a fixed sensor."""

    @property
    def name(self) -> str:
        """What it is."""
        return self._field('name')

    @property
    def symbol(self) -> str:
        """Its symbol on the figures."""
        return self._field('symbol')

    @property
    def frequency_hz(self) -> float:
        """Hz."""
        return self._field('frequency_hz')

    @property
    def carrier_order(self) -> float:
        """Multiples of the carrier's rotation frequency."""
        return self._field('carrier_order')


class FittedParameter(Result):
    """A fitted parameter."""

    @property
    def path(self) -> str:
        """Its spec path."""
        return self._field('path')

    @property
    def tie(self) -> list[str]:
        """Paths tied to it."""
        return self._field('tie')

    @property
    def value(self) -> float:
        """The value at the minimum."""
        return self._field('value')

    @property
    def lower(self) -> float:
        """Lower bound."""
        return self._field('lower')

    @property
    def upper(self) -> float:
        """Upper bound."""
        return self._field('upper')

    @property
    def at_bound(self) -> bool:
        """Whether the minimum is at a bound."""
        return self._field('at_bound')

    @property
    def flat(self) -> bool:
        """Whether ε is flat around the minimum (the frequencies do not determine it)."""
        return self._field('flat')


class FixedFrameActuators(Result):
    """The fixed-frame forces of one body's x/y actuators."""

    @property
    def body(self) -> str:
        """The body."""
        return self._field('body')

    @property
    def carrier_rad_s(self) -> float:
        """Carrier speed Ω, rad/s."""
        return self._field('carrier_rad_s')

    @property
    def at_assigned_poles(self) -> "Records[FixedFrameForce]":
        """At the assigned poles' frequencies."""
        return self._field('at_assigned_poles', FixedFrameForce, 'many')

    @property
    def sweep(self) -> "FixedSweep":
        """Over the frequencies."""
        return self._field('sweep', FixedSweep, 'one')


class FixedFrameForce(Result):
    """A rotating-frame x/y actuator pair seen from the fixed frame, where actuators stand: the rotating
force (u_x, u_y) turned by the carrier angle Ωt. With u = Im(U·e^{iωt}) and z = u_x + i·u_y, the fixed
force is Z = e^{iΩt}·z = A₊·e^{i(ω+Ω)t} + A₋·e^{−i(ω−Ω)t}, A₊ = (U_x + iU_y)/2i, A₋ = −(Ū_x + iŪ_y)/2i:
lines at ω + Ω and |ω − Ω| with amplitudes |U_x + iU_y|/2 and |U_x − iU_y|/2 in each fixed direction
(for a counter-clockwise carrier, Ω > 0)."""

    @property
    def frequency_rad_s(self) -> float:
        """Excitation frequency ω, rad/s."""
        return self._field('frequency_rad_s')

    @property
    def lines(self) -> list:
        """The lines: (frequency rad/s, amplitude N in each fixed direction), ω + Ω first."""
        return self._field('lines')

    @property
    def peak_n(self) -> float:
        """Largest fixed-frame force in X and in Y (the two lines in phase), N."""
        return self._field('peak_n')

    @property
    def rms_n(self) -> float:
        """RMS force in X and in Y, N."""
        return self._field('rms_n')

    @property
    def mean_power_w(self) -> float:
        """Mean power the stationary actuator pair delivers to the body (its force times the body's
fixed-frame velocity), W."""
        return self._field('mean_power_w')

    @property
    def rotating_mean_power_w(self) -> float:
        """Mean power in the rotating frame, ½·Re(u·conj(iω·y)) summed over the pair, W."""
        return self._field('rotating_mean_power_w')

    @property
    def rotating_force_n(self) -> np.ndarray:
        """The rotating-frame force amplitudes U_x, U_y as [re, im] (u = Im(U·e^{iωt})), N."""
        return self._field('rotating_force_n')


class FixedSweep(Result):
    """Fixed-frame force lines over frequency."""

    @property
    def lines_plus(self) -> list:
        """(ω + Ω rad/s, amplitude N)."""
        return self._field('lines_plus')

    @property
    def lines_minus(self) -> list:
        """(|ω − Ω| rad/s, amplitude N)."""
        return self._field('lines_minus')

    @property
    def peak_n(self) -> np.ndarray:
        """Peak force per direction, N."""
        return self._field('peak_n')

    @property
    def mean_power_w(self) -> np.ndarray:
        """Mean power, W."""
        return self._field('mean_power_w')


class Frf(Result):
    """One estimated FRF (response to one reference)."""

    @property
    def response(self) -> str:
        """Response channel."""
        return self._field('response')

    @property
    def reference(self) -> str:
        """Reference channel."""
        return self._field('reference')

    @property
    def h1_re(self) -> np.ndarray:
        """H1, real and imaginary parts, in the output quantity per newton."""
        return self._field('h1_re')

    @property
    def h1_im(self) -> np.ndarray:
        """H1, imaginary parts."""
        return self._field('h1_im')

    @property
    def h2_re(self) -> Optional[np.ndarray]:
        """H2 (one reference only), real parts."""
        return self._field('h2_re')

    @property
    def h2_im(self) -> Optional[np.ndarray]:
        """H2, imaginary parts."""
        return self._field('h2_im')

    @property
    def hv_re(self) -> np.ndarray:
        """Hv, real parts."""
        return self._field('hv_re')

    @property
    def hv_im(self) -> np.ndarray:
        """Hv, imaginary parts."""
        return self._field('hv_im')

    @property
    def coherence(self) -> np.ndarray:
        """Ordinary coherence γ²."""
        return self._field('coherence')

    @property
    def random_error(self) -> np.ndarray:
        """The random error of |H1| that the coherence implies (normalised; null where γ² = 0)."""
        return self._field('random_error')

    @property
    def coherent_from_hz(self) -> Optional[float]:
        """The lowest frequency from which γ² stays ≥ 0.9 over at least 90 % of the band above, Hz."""
        return self._field('coherent_from_hz')

    @property
    def coherent_share(self) -> float:
        """Share of the band with γ² ≥ 0.9."""
        return self._field('coherent_share')


class GainsResult(Result):
    """The gains."""

    @property
    def stiffness(self) -> np.ndarray:
        """Displacement gains G, N/m."""
        return self._field('stiffness')

    @property
    def damping(self) -> np.ndarray:
        """Velocity gains F, N·s/m."""
        return self._field('damping')


class GainsResult2(Result):
    """The gains."""

    @property
    def stiffness(self) -> np.ndarray:
        """Displacement gains, N/m."""
        return self._field('stiffness')

    @property
    def damping(self) -> np.ndarray:
        """Velocity gains, N·s/m."""
        return self._field('damping')


class GrowingPole(Result):
    """A growing pole."""

    @property
    def pole(self) -> np.ndarray:
        """[Re(s) 1/s, Im(s) rad/s]."""
        return self._field('pole')

    @property
    def stability(self) -> Literal["rigid_body", "stable", "divergence", "flutter"]:
        """How it grows."""
        return self._field('stability')

    @property
    def mode_type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Its mode's type."""
        return self._field('mode_type')

    @property
    def frequency_hz(self) -> float:
        """Its frequency, Hz."""
        return self._field('frequency_hz')


class Harmonic(Result):
    """A mesh harmonic and its sidebands."""

    @property
    def harmonic(self) -> int:
        """The harmonic h."""
        return self._field('harmonic')

    @property
    def frequency_hz(self) -> float:
        """h·f_m, Hz."""
        return self._field('frequency_hz')

    @property
    def sidebands(self) -> "Records[Sidebands]":
        """Sidebands by the rotation that modulates."""
        return self._field('sidebands', Sidebands, 'many')


class History(Result):
    """Mesh forces against time at one operating point."""

    @property
    def carrier_rpm(self) -> float:
        """Carrier speed, rpm."""
        return self._field('carrier_rpm')

    @property
    def torque_nm(self) -> float:
        """Sun input torque, N·m."""
        return self._field('torque_nm')

    @property
    def time_s(self) -> np.ndarray:
        """Time from the start of the shown cycles, s."""
        return self._field('time_s')

    @property
    def meshes(self) -> "Records[MeshHistory]":
        """Each mesh's force."""
        return self._field('meshes', MeshHistory, 'many')


class IdentifiedMode(Result):
    """One identified mode."""

    @property
    def mode(self) -> int:
        """Mode number (ascending frequency)."""
        return self._field('mode')

    @property
    def frequency_hz(self) -> float:
        """Natural frequency |λ|/2π, Hz."""
        return self._field('frequency_hz')

    @property
    def damping_ratio(self) -> float:
        """Damping ratio −Re λ/|λ|."""
        return self._field('damping_ratio')

    @property
    def pole(self) -> np.ndarray:
        """The pole λ [Re, Im], rad/s."""
        return self._field('pole')

    @property
    def order(self) -> int:
        """The model order it was taken at."""
        return self._field('order')

    @property
    def stable_orders(self) -> int:
        """Successive orders over which it is stable."""
        return self._field('stable_orders')

    @property
    def participation(self) -> np.ndarray:
        """The participation vector, one complex entry [Re, Im] per reference (unit norm)."""
        return self._field('participation')

    @property
    def shape(self) -> "Records[ShapeEntry]":
        """The mode shape: the residues at the channels (with several references, projected on the
participation vector), scaled so that the largest entry is 1."""
        return self._field('shape', ShapeEntry, 'many')

    @property
    def mpc(self) -> float:
        """Modal phase collinearity (1: a real, normal mode; 0: fully complex); its complement 1 − MPC is the
modal complexity factor."""
        return self._field('mpc')

    @property
    def mpd_deg(self) -> float:
        """Mean phase deviation of the shape's components from their best straight line, degrees (0: a real,
normal mode; Reynders et al. 2012)."""
        return self._field('mpd_deg')

    @property
    def residues(self) -> np.ndarray:
        """The residues of each FRF (channel-major, then reference) [Re, Im], m/N·s⁻¹."""
        return self._field('residues')


class IndicatorPca(Result):
    """The PCA of the indicators."""

    @property
    def explained(self) -> np.ndarray:
        """The share of the variance of PC1 and PC2."""
        return self._field('explained')

    @property
    def scores(self) -> "Records[PcaScore]":
        """Every block's scores."""
        return self._field('scores', PcaScore, 'many')


class IndicatorValue(Result):
    """One indicator's value."""

    @property
    def indicator(self) -> str:
        """The indicator."""
        return self._field('indicator')

    @property
    def value(self) -> float:
        """Its value."""
        return self._field('value')


class Influence(Result):
    """Spearman's ρ of one parameter with one mode."""

    @property
    def grid(self) -> Optional[Result]:
        """The grid combination (with grid axes)."""
        return self._field('grid')

    @property
    def path(self) -> str:
        """The parameter."""
        return self._field('path')

    @property
    def mode(self) -> str:
        """The mode, e.g. `translational 3`."""
        return self._field('mode')

    @property
    def value(self) -> Optional[float]:
        """ρ."""
        return self._field('value')

    @property
    def share(self) -> Optional[float]:
        """ρ² over the mode's Σρ²."""
        return self._field('share')


class InputResult(Result):
    """The driven member."""

    @property
    def member(self) -> Literal["carrier", "sun", "ring", "planet"]:
        """Which."""
        return self._field('member')

    @property
    def rpm(self) -> float:
        """Its speed, rpm."""
        return self._field('rpm')


class Kurtogram(Result):
    """A kurtogram."""

    @property
    def frame_lengths(self) -> np.ndarray:
        """Frame lengths, samples."""
        return self._field('frame_lengths')

    @property
    def spectral_kurtosis(self) -> np.ndarray:
        """spectral_kurtosis[level][bin], bins k·fs/N_w."""
        return self._field('spectral_kurtosis')

    @property
    def best_frame_length(self) -> int:
        """The frame length of the maximum."""
        return self._field('best_frame_length')

    @property
    def best_sk(self) -> float:
        """The maximum."""
        return self._field('best_sk')

    @property
    def best_frequency_hz(self) -> float:
        """Where it is, Hz."""
        return self._field('best_frequency_hz')


class Leads(Result):
    """Mesh leads, cycles."""

    @property
    def ring_planet(self) -> np.ndarray:
        """Ring–planet meshes."""
        return self._field('ring_planet')

    @property
    def sun_planet(self) -> np.ndarray:
        """Sun–planet meshes."""
        return self._field('sun_planet')


class Line(Result):
    """One excitation line f = order·(input rpm)/60."""

    @property
    def name(self) -> str:
        """`low_speed mesh ×2`, `1× low_speed.sun, mid.carrier`."""
        return self._field('name')

    @property
    def stage(self) -> Optional[str]:
        """Its stage, for a mesh harmonic."""
        return self._field('stage')

    @property
    def order(self) -> float:
        """Events per input revolution (Hz per input rpm × 60)."""
        return self._field('order')

    @property
    def mesh(self) -> bool:
        """Whether it is a mesh harmonic (else a member's rotation)."""
        return self._field('mesh')


class MacPair(Result):
    """An identified mode paired with a model mode."""

    @property
    def identified(self) -> int:
        """Identified mode number."""
        return self._field('identified')

    @property
    def model(self) -> int:
        """Model mode number (in `model_modes`)."""
        return self._field('model')

    @property
    def mac(self) -> float:
        """Their MAC."""
        return self._field('mac')

    @property
    def identified_hz(self) -> float:
        """Identified frequency, Hz."""
        return self._field('identified_hz')

    @property
    def model_hz(self) -> float:
        """Model frequency, Hz."""
        return self._field('model_hz')

    @property
    def difference_percent(self) -> float:
        """(model − identified)/identified, %."""
        return self._field('difference_percent')


class Margin(Result):
    """The resonance margin of one excitation line over the operating range."""

    @property
    def excitation(self) -> str:
        """The line's name."""
        return self._field('excitation')

    @property
    def branch(self) -> int:
        """The nearest branch (0-based)."""
        return self._field('branch')

    @property
    def margin_pct(self) -> float:
        """The smallest |f_line − f_branch|/f_branch over the operating range, %."""
        return self._field('margin_pct')

    @property
    def speed_rpm(self) -> float:
        """The input speed where it is smallest, rpm."""
        return self._field('speed_rpm')

    @property
    def risk(self) -> bool:
        """Whether the margin is under the risk threshold."""
        return self._field('risk')


class Marker(Result):
    """A frequency marked on the plots."""

    @property
    def frequency_hz(self) -> float:
        """Hz."""
        return self._field('frequency_hz')

    @property
    def label(self) -> str:
        """Its label (empty for a natural frequency)."""
        return self._field('label')


class MaxDifference(Result):
    """The largest |relative difference| of each mode type at one speed."""

    @property
    def speed_rpm(self) -> float:
        """Carrier speed, rpm."""
        return self._field('speed_rpm')

    @property
    def rotational(self) -> float:
        """Over the rotational modes."""
        return self._field('rotational')

    @property
    def translational(self) -> float:
        """Over the translational modes."""
        return self._field('translational')

    @property
    def planet(self) -> float:
        """Over the planet modes."""
        return self._field('planet')


class MeanMode(Result):
    """A mode of the mean system."""

    @property
    def mode(self) -> int:
        """Its number among the elastic modes (by frequency)."""
        return self._field('mode')

    @property
    def frequency_hz(self) -> float:
        """Natural frequency, Hz."""
        return self._field('frequency_hz')

    @property
    def type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Lin & Parker type."""
        return self._field('type')


class MemberSpeed(Result):
    """One member's speed."""

    @property
    def member(self) -> str:
        """`stage.member` or a lumped inertia's id."""
        return self._field('member')

    @property
    def speed_rpm(self) -> float:
        """Speed, rpm (signed: negative turns against the input)."""
        return self._field('speed_rpm')

    @property
    def rotation_hz(self) -> float:
        """Rotation frequency |n|/60, Hz."""
        return self._field('rotation_hz')


class MemberSpeeds(Result):
    """Every member's speed, rpm."""

    @property
    def carrier(self) -> float:
        """Carrier."""
        return self._field('carrier')

    @property
    def sun(self) -> float:
        """Sun."""
        return self._field('sun')

    @property
    def ring(self) -> float:
        """Ring."""
        return self._field('ring')

    @property
    def planet_absolute(self) -> float:
        """Planet, absolute."""
        return self._field('planet_absolute')

    @property
    def planet_relative(self) -> float:
        """Planet relative to the carrier."""
        return self._field('planet_relative')


class MeshForce(Result):
    """The dynamic force of one mesh of the train under one excitation."""

    @property
    def excitation(self) -> int:
        """The excitation (index into `excitations`)."""
        return self._field('excitation')

    @property
    def mesh(self) -> str:
        """`low_speed sun–planet`, `high_speed wheel–pinion`."""
        return self._field('mesh')

    @property
    def stage(self) -> str:
        """Its stage."""
        return self._field('stage')

    @property
    def amplitude_n(self) -> np.ndarray:
        """The largest amplitude over the stage's planets of k·(b·x + e), N, at each speed."""
        return self._field('amplitude_n')

    @property
    def factor(self) -> np.ndarray:
        """The same over k·E (k the excited mesh's stiffness), the force of the error on a rigid train: the
dynamic factor of the error."""
        return self._field('factor')

    @property
    def excited(self) -> bool:
        """Whether this mesh carries the excitation's error."""
        return self._field('excited')


class MeshHistory(Result):
    """One mesh's force against time."""

    @property
    def mesh(self) -> Literal["sun_planet", "ring_planet"]:
        """Which mesh."""
        return self._field('mesh')

    @property
    def planet(self) -> int:
        """Its planet (1-based)."""
        return self._field('planet')

    @property
    def static_force_n(self) -> float:
        """Its static force, N."""
        return self._field('static_force_n')

    @property
    def force_n(self) -> np.ndarray:
        """Its force at each time, N."""
        return self._field('force_n')


class MeshPeak(Result):
    """The largest PSD within ±5 % of the predicted mesh frequency."""

    @property
    def frequency_hz(self) -> Optional[float]:
        """Its frequency, Hz (null without power in the band)."""
        return self._field('frequency_hz')

    @property
    def level_db(self) -> Optional[float]:
        """Its level, dB re `units.db_reference` (without `units:`, 1 unit²/Hz)."""
        return self._field('level_db')

    @property
    def predicted_hz(self) -> float:
        """Eq. 6.1's mesh frequency, Hz."""
        return self._field('predicted_hz')

    @property
    def note(self) -> Optional[str]:
        """Why there is no peak."""
        return self._field('note')

    @property
    def near_modes(self) -> "Records[NearMode]":
        """The PSD near the model's first natural frequencies."""
        return self._field('near_modes', NearMode, 'many')


class MeshPhase(Result):
    """One mesh's phase."""

    @property
    def mesh(self) -> Literal["sun_planet", "ring_planet"]:
        """Which mesh."""
        return self._field('mesh')

    @property
    def planet(self) -> int:
        """Its planet."""
        return self._field('planet')

    @property
    def phase(self) -> float:
        """Its lead, a fraction of a cycle in [0, 1)."""
        return self._field('phase')


class MeshResult(Result):
    """One mesh kind's results (over its planets)."""

    @property
    def static_force_n(self) -> np.ndarray:
        """Static mesh force of each planet, N."""
        return self._field('static_force_n')

    @property
    def peak_force_n(self) -> np.ndarray:
        """Peak dynamic mesh force of each planet, N."""
        return self._field('peak_force_n')

    @property
    def dynamic_factor(self) -> float:
        """Dynamic factor: the largest peak over the static force."""
        return self._field('dynamic_factor')

    @property
    def load_sharing_factor(self) -> float:
        """Load-sharing factor: the largest planet peak over the mean of the planets' peaks."""
        return self._field('load_sharing_factor')

    @property
    def separation_fraction(self) -> float:
        """The largest fraction of the recorded time any of these meshes spends with its teeth apart."""
        return self._field('separation_fraction')

    @property
    def back_contact(self) -> bool:
        """Whether some mesh touched on its back flank."""
        return self._field('back_contact')


class ModeResult(Result):
    """One mode."""

    @property
    def index(self) -> int:
        """Mode number (1-based, frequency order)."""
        return self._field('index')

    @property
    def frequency_hz(self) -> Optional[float]:
        """Natural frequency, Hz (damped: Im(s)/2π)."""
        return self._field('frequency_hz')

    @property
    def damping_ratio(self) -> Optional[float]:
        """Damping ratio ζ = −Re(s)/|s|."""
        return self._field('damping_ratio')

    @property
    def stability(self) -> Literal["rigid_body", "stable", "divergence", "flutter"]:
        """How its pole behaves."""
        return self._field('stability')

    @property
    def type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Its Lin & Parker type."""
        return self._field('type')

    @property
    def multiplicity(self) -> int:
        """How many modes share its frequency."""
        return self._field('multiplicity')

    @property
    def pole(self) -> np.ndarray:
        """The pole s [Re 1/s, Im rad/s]."""
        return self._field('pole')

    @property
    def real_pole(self) -> bool:
        """Whether its pole pair is real (no oscillation)."""
        return self._field('real_pole')

    @property
    def shape(self) -> np.ndarray:
        """The shape (real part), largest component +1, in the order of `dofs`."""
        return self._field('shape')

    @property
    def shape_imag(self) -> Optional[np.ndarray]:
        """The shape's imaginary part, when it has one."""
        return self._field('shape_imag')


class ModeResult2(Result):
    """One mode."""

    @property
    def mode(self) -> int:
        """Its number among the compared modes."""
        return self._field('mode')

    @property
    def frequency_hz(self) -> float:
        """Undamped natural frequency, Hz."""
        return self._field('frequency_hz')

    @property
    def type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Its type."""
        return self._field('type')

    @property
    def seen(self) -> float:
        """The (weighted) size of its shape at the sensors over its size at every coordinate: 0 means the
sensors do not see it."""
        return self._field('seen')


class ModeSummary(Result):
    """Statistics of one tracked mode over the cases."""

    @property
    def grid(self) -> Optional[Result]:
        """The grid combination (with grid axes)."""
        return self._field('grid')

    @property
    def type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Its type."""
        return self._field('type')

    @property
    def order(self) -> int:
        """Its order within the type (1-based; in a train within the type and stage)."""
        return self._field('order')

    @property
    def stage(self) -> Optional[str]:
        """In a train: the stage a translational or planet mode is confined to."""
        return self._field('stage')

    @property
    def count(self) -> int:
        """Cases it appears in."""
        return self._field('count')

    @property
    def nominal_hz(self) -> Optional[float]:
        """At the spec's values, Hz."""
        return self._field('nominal_hz')

    @property
    def mean_hz(self) -> Optional[float]:
        """Mean, Hz."""
        return self._field('mean_hz')

    @property
    def std_hz(self) -> Optional[float]:
        """Standard deviation, Hz."""
        return self._field('std_hz')

    @property
    def q05_hz(self) -> Optional[float]:
        """5 % quantile, Hz."""
        return self._field('q05_hz')

    @property
    def q50_hz(self) -> Optional[float]:
        """Median, Hz."""
        return self._field('q50_hz')

    @property
    def q95_hz(self) -> Optional[float]:
        """95 % quantile, Hz."""
        return self._field('q95_hz')

    @property
    def min_hz(self) -> Optional[float]:
        """Smallest, Hz."""
        return self._field('min_hz')

    @property
    def max_hz(self) -> Optional[float]:
        """Largest, Hz."""
        return self._field('max_hz')


class ModelComparison(Result):
    """The identified modes against the model's undamped modes in the band."""

    @property
    def coordinates(self) -> list[str]:
        """The channels' model coordinates."""
        return self._field('coordinates')

    @property
    def model_modes(self) -> "Records[ModelMode]":
        """The model's elastic modes in the band."""
        return self._field('model_modes', ModelMode, 'many')

    @property
    def mac(self) -> np.ndarray:
        """MAC[identified][model] at the channels."""
        return self._field('mac')

    @property
    def auto_mac(self) -> np.ndarray:
        """The auto-MAC of the model modes at the channels (which model modes the sensors can tell apart)."""
        return self._field('auto_mac')

    @property
    def identified_auto_mac(self) -> np.ndarray:
        """The auto-MAC of the identified modes (distinct modes that look alike at the channels: too few
channels, or a spurious mode)."""
        return self._field('identified_auto_mac')

    @property
    def comac(self) -> np.ndarray:
        """The COMAC of the pairs at each coordinate (in `coordinates`' order; empty without a pair)."""
        return self._field('comac')

    @property
    def threshold(self) -> float:
        """The MAC threshold of a pair."""
        return self._field('threshold')

    @property
    def frequency_window(self) -> float:
        """The largest relative frequency difference of a pair."""
        return self._field('frequency_window')

    @property
    def pairs(self) -> "Records[MacPair]":
        """The pairs by MAC (the largest total MAC, each mode once, at or above the threshold)."""
        return self._field('pairs', MacPair, 'many')

    @property
    def planet_angles_deg(self) -> np.ndarray:
        """The planets' angles, degrees (the geometry of the modes file)."""
        return self._field('planet_angles_deg')

    @property
    def radii(self) -> "Radii":
        """The radii of the geometry of the modes file."""
        return self._field('radii', Radii, 'one')


class ModelMode(Result):
    """A model mode."""

    @property
    def mode(self) -> int:
        """Mode number among the model's elastic modes in the band."""
        return self._field('mode')

    @property
    def frequency_hz(self) -> float:
        """Natural frequency (undamped, fixed frame), Hz."""
        return self._field('frequency_hz')

    @property
    def type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Its type."""
        return self._field('type')


class MovedPole(Result):
    """An open-loop pole and the closed-loop pole it became."""

    @property
    def open(self) -> np.ndarray:
        """Open loop [Re, Im]."""
        return self._field('open')

    @property
    def closed(self) -> np.ndarray:
        """Closed loop [Re, Im]."""
        return self._field('closed')


class NearMode(Result):
    """The largest PSD within ±3 % of a natural frequency."""

    @property
    def natural_frequency_hz(self) -> float:
        """The model's natural frequency, Hz."""
        return self._field('natural_frequency_hz')

    @property
    def level_db(self) -> float:
        """The level there, dB re `units.db_reference` (without `units:`, 1 unit²/Hz)."""
        return self._field('level_db')

    @property
    def at_hz(self) -> float:
        """Where, Hz."""
        return self._field('at_hz')


class NoiseResult(Result):
    """The noise put on synthetic receptances."""

    @property
    def level(self) -> float:
        """Relative RMS of the complex noise."""
        return self._field('level')

    @property
    def seed(self) -> int:
        """The seed."""
        return self._field('seed')


class ObservedResult(Result):
    """An observed resonance against the model."""

    @property
    def carrier_rpm(self) -> float:
        """Carrier speed, rpm."""
        return self._field('carrier_rpm')

    @property
    def frequency_hz(self) -> float:
        """Frequency, Hz."""
        return self._field('frequency_hz')

    @property
    def nearest_mode(self) -> Optional[str]:
        """The mode whose median is nearest."""
        return self._field('nearest_mode')

    @property
    def modes_within_margin(self) -> "Records[WithinMargin]":
        """The modes within the margin in some case."""
        return self._field('modes_within_margin', WithinMargin, 'many')

    @property
    def explained(self) -> bool:
        """Whether some mode comes within the margin."""
        return self._field('explained')


class Onset(Result):
    """Where separation starts at one speed."""

    @property
    def carrier_rpm(self) -> float:
        """Carrier speed, rpm."""
        return self._field('carrier_rpm')

    @property
    def separates_up_to_nm(self) -> Optional[float]:
        """The largest torque of the grid at which some mesh separates, N·m (none: no separation)."""
        return self._field('separates_up_to_nm')

    @property
    def in_contact_from_nm(self) -> Optional[float]:
        """The next torque of the grid, at and above which the teeth stay together, N·m (none: they separate
at every torque given)."""
        return self._field('in_contact_from_nm')


class OperatingPoint(Result):
    """A table of measured operating points."""

    @property
    def label(self) -> str:
        """Its caption."""
        return self._field('label')

    @property
    def member(self) -> Literal["carrier", "sun", "ring", "planet"]:
        """Which member's speed was measured."""
        return self._field('member')

    @property
    def rpm(self) -> np.ndarray:
        """The measured speeds, rpm."""
        return self._field('rpm')

    @property
    def carrier_rpm(self) -> np.ndarray:
        """The carrier speeds they give, rpm."""
        return self._field('carrier_rpm')

    @property
    def mesh_frequency_hz(self) -> np.ndarray:
        """Mesh frequencies from eq. 6.1, Hz."""
        return self._field('mesh_frequency_hz')

    @property
    def measured_mesh_hz(self) -> Optional[np.ndarray]:
        """Mesh frequencies read off the spectra, Hz."""
        return self._field('measured_mesh_hz')


class OrderCut(Result):
    """One order against speed."""

    @property
    def order(self) -> float:
        """Carrier order."""
        return self._field('order')

    @property
    def label(self) -> str:
        """Its name, e.g. "1× mesh"."""
        return self._field('label')

    @property
    def mesh_harmonic(self) -> Optional[int]:
        """The mesh harmonic it is, if one."""
        return self._field('mesh_harmonic')

    @property
    def rpm(self) -> np.ndarray:
        """Each block's mean speed, rpm."""
        return self._field('rpm')

    @property
    def channels(self) -> "Records[ChannelCut]":
        """Amplitude (peak) of the order at each block, per channel, m/s²."""
        return self._field('channels', ChannelCut, 'many')

    @property
    def combined(self) -> np.ndarray:
        """√(Σ amplitude²) over the channels, m/s²."""
        return self._field('combined')

    @property
    def peaks(self) -> "Records[Peak]":
        """The resonance peaks of `combined`."""
        return self._field('peaks', Peak, 'many')


class OrderMap(Result):
    """The speed–order map."""

    @property
    def rpm(self) -> np.ndarray:
        """Row speeds, rpm."""
        return self._field('rpm')

    @property
    def order(self) -> np.ndarray:
        """Column orders (of the carrier)."""
        return self._field('order')

    @property
    def db(self) -> np.ndarray:
        """Amplitude, dB re 1 m/s² (power mean over the channels) [row][column]."""
        return self._field('db')


class OtherSolution(Result):
    """Another gain set that assigns the poles."""

    @property
    def stiffness(self) -> np.ndarray:
        """Displacement gains, N/m."""
        return self._field('stiffness')

    @property
    def damping(self) -> np.ndarray:
        """Velocity gains, N·s/m."""
        return self._field('damping')

    @property
    def stable(self) -> bool:
        """Whether its closed loop is stable."""
        return self._field('stable')


class OverCase(Result):
    """The modes at one `over` value."""

    @property
    def value(self) -> Optional[float]:
        """The parameter's value."""
        return self._field('value')

    @property
    def dofs(self) -> list[str]:
        """The degrees of freedom."""
        return self._field('dofs')

    @property
    def planet_angles_deg(self) -> np.ndarray:
        """The planets' angles, degrees."""
        return self._field('planet_angles_deg')

    @property
    def modes(self) -> "Records[ModeResult]":
        """The modes in frequency order."""
        return self._field('modes', ModeResult, 'many')


class OverPath(Result):
    """The parameter of an `over` sweep."""

    @property
    def path(self) -> str:
        """Its spec path, e.g. `gear.planets`."""
        return self._field('path')


class Overlaid(Result):
    """A measured point receptance and the model's at the same frequencies."""

    @property
    def coordinate(self) -> str:
        """`body.dir`."""
        return self._field('coordinate')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """The measured frequencies, Hz."""
        return self._field('frequencies_hz')

    @property
    def measured_db(self) -> np.ndarray:
        """Measured magnitude, dB re 1 m/N."""
        return self._field('measured_db')

    @property
    def model_db(self) -> np.ndarray:
        """The model's magnitude, dB re 1 m/N (null at 0 Hz)."""
        return self._field('model_db')


class Parameter(Result):
    """A varied parameter."""

    @property
    def path(self) -> str:
        """Its path(s)."""
        return self._field('path')

    @property
    def label(self) -> str:
        """Its name in tables and plots."""
        return self._field('label')

    @property
    def distribution(self) -> str:
        """How it is drawn."""
        return self._field('distribution')

    @property
    def nominal(self) -> Optional[float]:
        """The spec's value."""
        return self._field('nominal')

    @property
    def drawn_min(self) -> Optional[float]:
        """The smallest value drawn."""
        return self._field('drawn_min')

    @property
    def drawn_max(self) -> Optional[float]:
        """The largest value drawn."""
        return self._field('drawn_max')


class PcaScore(Result):
    """One block's principal-component scores."""

    @property
    def recording(self) -> str:
        """Its recording."""
        return self._field('recording')

    @property
    def pc1(self) -> float:
        """Score on PC1."""
        return self._field('pc1')

    @property
    def pc2(self) -> float:
        """Score on PC2."""
        return self._field('pc2')


class Peak(Result):
    """A peak of an order cut."""

    @property
    def rpm(self) -> float:
        """Speed, rpm."""
        return self._field('rpm')

    @property
    def amplitude(self) -> float:
        """Combined amplitude, m/s²."""
        return self._field('amplitude')


class PhasingCheck(Result):
    """One harmonic's phasing rule against the modal forces of the computed force vector."""

    @property
    def rule(self) -> "PhasingRule":
        """The rule (`kinematics::phasing_rule`)."""
        return self._field('rule', PhasingRule, 'one')

    @property
    def relative_modal_force(self) -> np.ndarray:
        """The largest modal force |φᴴF|/|φ| on rotational, translational and planet modes (undamped modes at
zero speed), over the largest on any mode: zero to rounding for a family the rule excludes; null
for a family the gear has no elastic mode of."""
        return self._field('relative_modal_force')


class PhasingRule(Result):
    """Which mode families a mesh harmonic can excite."""

    @property
    def harmonic(self) -> int:
        """The mesh harmonic l."""
        return self._field('harmonic')

    @property
    def rotational(self) -> bool:
        """Rotational modes (l·Z_s/N whole)."""
        return self._field('rotational')

    @property
    def translational(self) -> bool:
        """Translational modes ((l·Z_s ± 1)/N whole)."""
        return self._field('translational')

    @property
    def planet(self) -> bool:
        """Planet modes (neither; they exist for N ≥ 4)."""
        return self._field('planet')


class Point(Result):
    """One point of the chart."""

    @property
    def max_multiplier(self) -> float:
        """The largest Floquet multiplier's modulus (the rigid-body drift multiplier 1 left out)."""
        return self._field('max_multiplier')

    @property
    def growth_rate_per_s(self) -> float:
        """The growth rate ln|μ|max·f_mesh, 1/s (negative: decaying)."""
        return self._field('growth_rate_per_s')

    @property
    def unstable(self) -> bool:
        """Whether some multiplier lies outside the unit circle (by more than [`UNSTABLE_ABOVE`])."""
        return self._field('unstable')


class PointResult(Result):
    """One operating point."""

    @property
    def carrier_rpm(self) -> float:
        """Carrier speed, rpm."""
        return self._field('carrier_rpm')

    @property
    def torque_nm(self) -> float:
        """Sun input torque, N·m."""
        return self._field('torque_nm')

    @property
    def mesh_frequency_hz(self) -> float:
        """Mesh frequency, Hz."""
        return self._field('mesh_frequency_hz')

    @property
    def period_cycles(self) -> Optional[int]:
        """The number of mesh cycles after which every mesh force repeats over the record (to 1 % of the
largest peak), up to 8; none: the response has not settled or is not periodic (separating teeth can
make it chaotic), so its peaks depend on the record."""
        return self._field('period_cycles')

    @property
    def sun_planet(self) -> "MeshResult":
        """Sun–planet meshes."""
        return self._field('sun_planet', MeshResult, 'one')

    @property
    def ring_planet(self) -> "MeshResult":
        """Ring–planet meshes."""
        return self._field('ring_planet', MeshResult, 'one')


class Powers(Result):
    """Powers, W."""

    @property
    def input(self) -> float:
        """In."""
        return self._field('input')

    @property
    def output(self) -> float:
        """Out (negative: delivered)."""
        return self._field('output')


class Psd(Result):
    """Welch PSDs."""

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Frequencies, Hz."""
        return self._field('frequencies_hz')

    @property
    def resolution_hz(self) -> float:
        """Resolution, Hz."""
        return self._field('resolution_hz')

    @property
    def channels(self) -> "Records[PsdChannel]":
        """One per coordinate."""
        return self._field('channels', PsdChannel, 'many')


class PsdChannel(Result):
    """The PSD of one coordinate's acceleration."""

    @property
    def coordinate(self) -> str:
        """`body.dir`."""
        return self._field('coordinate')

    @property
    def psd_m2_s4_per_hz(self) -> np.ndarray:
        """PSD, (m/s²)²/Hz."""
        return self._field('psd_m2_s4_per_hz')

    @property
    def peak_hz(self) -> float:
        """Its highest peak above 0 Hz, Hz."""
        return self._field('peak_hz')


class Radii(Result):
    """The base radii of the sun, planets and ring and the carrier's pin-circle radius, metres."""

    @property
    def sun(self) -> float:
        """Sun base radius."""
        return self._field('sun')

    @property
    def planet(self) -> float:
        """Planet base radius (of a stepped planet, its sun-side step)."""
        return self._field('planet')

    @property
    def ring(self) -> float:
        """Ring base radius."""
        return self._field('ring')

    @property
    def carrier(self) -> float:
        """Carrier: the radius of the circle through the planet pins (the standard centre distance)."""
        return self._field('carrier')

    @property
    def source(self) -> Literal["module", "teeth", "schematic"]:
        """How they were found: `module` (teeth and module: the gear's own base radii), `teeth` (teeth
without a module: the teeth's proportions, ring pitch radius 0.1 m) or `schematic` (no teeth:
a drawing's proportions, ring base radius 0.1 m)."""
        return self._field('source')


class Range(Result):
    """Frequencies against one parameter."""

    @property
    def parameter(self) -> str:
        """The parameter path."""
        return self._field('parameter')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Per mode (sorted), the frequency at each value, Hz."""
        return self._field('frequencies_hz')

    @property
    def mode_types(self) -> list:
        """Per mode (sorted), its type at each value (a sorted mode changes type where branches veer)."""
        return self._field('mode_types')


class Ratios(Result):
    """Speed ratios (null where the member divided by does not turn)."""

    @property
    def input_to_output(self) -> Optional[float]:
        """Input over output."""
        return self._field('input_to_output')

    @property
    def carrier_to_sun(self) -> Optional[float]:
        """Carrier over sun."""
        return self._field('carrier_to_sun')

    @property
    def sun_to_carrier(self) -> Optional[float]:
        """Sun over carrier."""
        return self._field('sun_to_carrier')

    @property
    def carrier_to_planet(self) -> Optional[float]:
        """Carrier over planet (absolute)."""
        return self._field('carrier_to_planet')

    @property
    def planet_to_carrier(self) -> Optional[float]:
        """Planet (absolute) over carrier."""
        return self._field('planet_to_carrier')


class RecordInfo(Result):
    """One record."""

    @property
    def recording(self) -> str:
        """The recording it comes from."""
        return self._field('recording')

    @property
    def start_s(self) -> float:
        """Its first sample's time, s."""
        return self._field('start_s')

    @property
    def peak_force_n(self) -> float:
        """The largest |force| in it (first reference), N."""
        return self._field('peak_force_n')

    @property
    def double_hit_s(self) -> Optional[float]:
        """Time from the trigger to a second impact, s, if there is one."""
        return self._field('double_hit_s')

    @property
    def overloaded(self) -> list[str]:
        """Channels clipped in it."""
        return self._field('overloaded')

    @property
    def accepted(self) -> bool:
        """Whether it is averaged."""
        return self._field('accepted')


class RecordingPsd(Result):
    """The PSDs of one recording."""

    @property
    def id(self) -> str:
        """Its id."""
        return self._field('id')

    @property
    def source(self) -> str:
        """Where it came from."""
        return self._field('source')

    @property
    def sample_rate_hz(self) -> float:
        """Its sample rate, Hz."""
        return self._field('sample_rate_hz')

    @property
    def achieved_rate_hz(self) -> Optional[float]:
        """The raw rate before resampling, Hz."""
        return self._field('achieved_rate_hz')

    @property
    def condition(self) -> Result:
        """Its operating condition (e.g. `carrier_rpm`)."""
        return self._field('condition')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Its PSD frequencies, Hz."""
        return self._field('frequencies_hz')

    @property
    def channels(self) -> Result:
        """PSD per channel, in the units shown (`units.psd_unit`; without `units:`, SI unit²/Hz)."""
        return self._field('channels')

    @property
    def mesh_peak(self) -> Result:
        """The mesh peak per channel (with teeth and `carrier_rpm`)."""
        return self._field('mesh_peak')

    @property
    def markers(self) -> "Records[Marker]":
        """Its own carrier and sun rotation, mesh frequency and harmonics (from its `carrier_rpm`), Hz."""
        return self._field('markers', Marker, 'many')


class RecordingResult(Result):
    """One recording's condition."""

    @property
    def recording(self) -> str:
        """The recording."""
        return self._field('recording')

    @property
    def carrier_rpm(self) -> float:
        """Mean carrier speed from the tacho, rpm."""
        return self._field('carrier_rpm')

    @property
    def revolutions(self) -> int:
        """Revolutions averaged (the figure's average)."""
        return self._field('revolutions')

    @property
    def blocks(self) -> int:
        """Blocks of `block_revolutions` whose indicators are averaged."""
        return self._field('blocks')

    @property
    def effective_averages(self) -> float:
        """Effective number of averages."""
        return self._field('effective_averages')

    @property
    def noise_reduction_db(self) -> float:
        """The reduction of asynchronous noise power, 10·log10 of the averages, dB."""
        return self._field('noise_reduction_db')

    @property
    def asynchronous_rms(self) -> float:
        """RMS of the asynchronous part in one revolution."""
        return self._field('asynchronous_rms')

    @property
    def indicators(self) -> "Records[IndicatorValue]":
        """The indicators."""
        return self._field('indicators', IndicatorValue, 'many')

    @property
    def exceeded(self) -> list[str]:
        """The indicators above their thresholds."""
        return self._field('exceeded')

    @property
    def verdict(self) -> str:
        """`healthy` or `alarm` (some indicator above its threshold)."""
        return self._field('verdict')

    @property
    def tsa(self) -> np.ndarray:
        """The average, one revolution."""
        return self._field('tsa')

    @property
    def difference(self) -> np.ndarray:
        """Its difference signal."""
        return self._field('difference')

    @property
    def order_amplitudes(self) -> np.ndarray:
        """The amplitudes of its orders 0…N/2 (the order spectrum)."""
        return self._field('order_amplitudes')

    @property
    def kurtogram(self) -> "Kurtogram":
        """The kurtogram of the raw channel."""
        return self._field('kurtogram', Kurtogram, 'one')

    @property
    def envelope_band_hz(self) -> np.ndarray:
        """The envelope's band, Hz."""
        return self._field('envelope_band_hz')

    @property
    def envelope_frequencies_hz(self) -> np.ndarray:
        """Envelope spectrum frequencies, Hz."""
        return self._field('envelope_frequencies_hz')

    @property
    def envelope_amplitude(self) -> np.ndarray:
        """Envelope spectrum amplitudes, channel unit."""
        return self._field('envelope_amplitude')

    @property
    def sample_rate_hz(self) -> float:
        """The recording's sample rate, Hz."""
        return self._field('sample_rate_hz')


class Region(Result):
    """A run of unstable mesh frequencies at the largest variation."""

    @property
    def from_hz(self) -> float:
        """Its lowest and highest unstable mesh frequency on the grid, Hz."""
        return self._field('from_hz')

    @property
    def to_hz(self) -> float:
        """Highest."""
        return self._field('to_hz')

    @property
    def rpm(self) -> Optional[np.ndarray]:
        """The carrier speeds of `from_hz` and `to_hz`, rpm (with `carrier_rpm`)."""
        return self._field('rpm')

    @property
    def max_multiplier(self) -> float:
        """The largest multiplier in it."""
        return self._field('max_multiplier')

    @property
    def max_growth_rate_per_s(self) -> float:
        """The largest growth rate in it, 1/s (the response grows as e^{rate·t})."""
        return self._field('max_growth_rate_per_s')

    @property
    def resonance(self) -> "Resonance":
        """The combination (f_i + f_j)/k of mean-system modes nearest its centre."""
        return self._field('resonance', Resonance, 'one')

    @property
    def also_in_phase(self) -> Optional[bool]:
        """Whether the chart with every planet in phase has it too (false: only the phasing brings it)."""
        return self._field('also_in_phase')


class Residual(Result):
    """A measured frequency and its predicted partner."""

    @property
    def measured_hz(self) -> float:
        """Measured, Hz."""
        return self._field('measured_hz')

    @property
    def predicted_hz(self) -> float:
        """Predicted, Hz."""
        return self._field('predicted_hz')

    @property
    def mode(self) -> int:
        """The predicted mode's number."""
        return self._field('mode')


class Resonance(Result):
    """A parametric resonance condition f_mesh = (f_i + f_j)/k."""

    @property
    def i(self) -> int:
        """Mode i (1-based among the elastic modes)."""
        return self._field('i')

    @property
    def j(self) -> int:
        """Mode j (j = i: primary)."""
        return self._field('j')

    @property
    def k(self) -> int:
        """The order k."""
        return self._field('k')

    @property
    def mesh_frequency_hz(self) -> float:
        """(f_i + f_j)/k, Hz."""
        return self._field('mesh_frequency_hz')

    @property
    def label(self) -> str:
        """A label, e.g. "2·f5 (primary, k = 1)"."""
        return self._field('label')


class Resonance2(Result):
    """The resonance risk of one mode under one harmonic."""

    @property
    def grid(self) -> Optional[Result]:
        """The grid combination (with grid axes)."""
        return self._field('grid')

    @property
    def mode(self) -> str:
        """The mode."""
        return self._field('mode')

    @property
    def harmonic(self) -> str:
        """The harmonic."""
        return self._field('harmonic')

    @property
    def probability(self) -> Optional[float]:
        """The fraction of cases in which it comes within the margin somewhere in the range."""
        return self._field('probability')

    @property
    def worst_rpm(self) -> Optional[float]:
        """The speed where that is most likely, rpm."""
        return self._field('worst_rpm')

    @property
    def peak_probability(self) -> Optional[float]:
        """The fraction there."""
        return self._field('peak_probability')


class Response(Result):
    """The response of one coordinate to one excitation over the speeds."""

    @property
    def coordinate(self) -> str:
        """The coordinate: `low_speed.sun.x`, `generator.θ` (m, or rad for a lumped inertia)."""
        return self._field('coordinate')

    @property
    def excitation(self) -> int:
        """The excitation (index into `excitations`)."""
        return self._field('excitation')

    @property
    def amplitude(self) -> np.ndarray:
        """Displacement amplitude at each speed (m, rad for a lumped inertia); null where the excitation's
frequency is 0 (no steady state of a train free to turn)."""
        return self._field('amplitude')

    @property
    def phase_rad(self) -> np.ndarray:
        """Phase against planet 1's error of the excited mesh, rad."""
        return self._field('phase_rad')

    @property
    def peak_speed_rpm(self) -> Optional[float]:
        """The speed of the largest amplitude, rpm (none where it is 0 at every speed)."""
        return self._field('peak_speed_rpm')


class RotatingFrequency(Result):
    """A rotating-frame frequency at one speed."""

    @property
    def speed_rpm(self) -> float:
        """Carrier speed, rpm."""
        return self._field('speed_rpm')

    @property
    def frequency_hz(self) -> Optional[float]:
        """Rotating-frame natural frequency, Hz."""
        return self._field('frequency_hz')

    @property
    def difference_hz(self) -> Optional[float]:
        """Rotating minus fixed frequency, Hz."""
        return self._field('difference_hz')

    @property
    def relative_difference(self) -> Optional[float]:
        """The difference over the fixed frequency (null for a rigid-body mode at 0 Hz)."""
        return self._field('relative_difference')


class Row(Result):
    """One predicted mode and the frequency measured for it."""

    @property
    def mode(self) -> int:
        """Mode number."""
        return self._field('mode')

    @property
    def predicted_hz(self) -> float:
        """Predicted (undamped, fixed frame), Hz."""
        return self._field('predicted_hz')

    @property
    def type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Its type."""
        return self._field('type')

    @property
    def measured_hz(self) -> Optional[float]:
        """Measured, Hz."""
        return self._field('measured_hz')

    @property
    def difference_percent(self) -> Optional[float]:
        """|predicted − measured|/measured, %."""
        return self._field('difference_percent')

    @property
    def mac(self) -> Optional[float]:
        """The MAC of the pair, where the modes were paired by shape."""
        return self._field('mac')


class SensorResult(Result):
    """One sensor."""

    @property
    def coordinate(self) -> str:
        """The model coordinate."""
        return self._field('coordinate')

    @property
    def channel(self) -> Optional[str]:
        """The test's channel name."""
        return self._field('channel')


class ShapeEntry(Result):
    """A mode shape's entry at one channel."""

    @property
    def channel(self) -> str:
        """The channel."""
        return self._field('channel')

    @property
    def re(self) -> float:
        """Real part."""
        return self._field('re')

    @property
    def im(self) -> float:
        """Imaginary part."""
        return self._field('im')


class ShownUnits(Result):
    """The units a spectrum is shown in, resolved from [`UnitsSpec`]."""

    @property
    def quantity(self) -> str:
        """What the channels measure: `acceleration`, `velocity`, …."""
        return self._field('quantity')

    @property
    def unit(self) -> str:
        """The unit shown, as given (e.g. `g`)."""
        return self._field('unit')

    @property
    def si_factor(self) -> float:
        """What one of it is in SI (g: 9.80665)."""
        return self._field('si_factor')

    @property
    def psd_unit(self) -> str:
        """The PSD unit shown, e.g. `g²/Hz`."""
        return self._field('psd_unit')

    @property
    def db_reference(self) -> str:
        """The dB reference of a PSD level, e.g. `1 g²/Hz` or `1 (µm/s²)²/Hz`."""
        return self._field('db_reference')

    @property
    def reference_si(self) -> float:
        """The reference amplitude in SI (its square per hertz is 0 dB)."""
        return self._field('reference_si')


class Sideband(Result):
    """A line about a mesh harmonic at a fixed sensor."""

    @property
    def mesh_harmonic(self) -> int:
        """The mesh harmonic p."""
        return self._field('mesh_harmonic')

    @property
    def offset(self) -> int:
        """The offset q in carrier orders."""
        return self._field('offset')

    @property
    def carrier_order(self) -> int:
        """The carrier order p·Z_r + q."""
        return self._field('carrier_order')

    @property
    def healthy(self) -> bool:
        """Whether a healthy gear with equally spaced planets shows it ((p·Z_r + q)/N whole)."""
        return self._field('healthy')


class Sidebands(Result):
    """Sidebands h·f_m ± k·f_rot of one rotation."""

    @property
    def rotation(self) -> str:
        """`carrier`, `sun (relative)` or `planet (relative)`."""
        return self._field('rotation')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """h·f_m − f, h·f_m + f, h·f_m − 2f, … Hz (none when the member does not turn)."""
        return self._field('frequencies_hz')


class Speed(Result):
    """Speed against time."""

    @property
    def time_s(self) -> np.ndarray:
        """Time, s."""
        return self._field('time_s')

    @property
    def rpm(self) -> np.ndarray:
        """Carrier speed, rpm."""
        return self._field('rpm')


class SpeedMap(Result):
    """The speed–frequency map."""

    @property
    def rpm(self) -> np.ndarray:
        """Row speeds, rpm."""
        return self._field('rpm')

    @property
    def frequency_hz(self) -> np.ndarray:
        """Column frequencies, Hz."""
        return self._field('frequency_hz')

    @property
    def db(self) -> np.ndarray:
        """Amplitude, dB re 1 m/s² (power mean over the channels) [row][column]."""
        return self._field('db')

    @property
    def window_s(self) -> float:
        """The short-time window, s."""
        return self._field('window_s')


class SpeedRow(Result):
    """Every branch at one listed speed."""

    @property
    def speed_rpm(self) -> float:
        """The speed, rpm."""
        return self._field('speed_rpm')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Each branch's frequency, Hz."""
        return self._field('frequencies_hz')


class Split(Result):
    """A repeated group and its splitting."""

    @property
    def branches(self) -> np.ndarray:
        """The branches of the group (0-based)."""
        return self._field('branches')

    @property
    def type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Their type."""
        return self._field('type')

    @property
    def frequency_hz_at_start(self) -> float:
        """Their frequency at the first speed, Hz."""
        return self._field('frequency_hz_at_start')

    @property
    def frequencies_hz_at_top(self) -> np.ndarray:
        """Their frequencies at the last speed, Hz."""
        return self._field('frequencies_hz_at_top')

    @property
    def split_hz(self) -> float:
        """Highest minus lowest at the last speed, Hz."""
        return self._field('split_hz')


class StabilityUsed(Result):
    """The stability tolerances used."""

    @property
    def frequency(self) -> float:
        """Relative frequency change."""
        return self._field('frequency')

    @property
    def damping(self) -> float:
        """Relative damping change."""
        return self._field('damping')

    @property
    def vector(self) -> float:
        """1 − MAC of the participation vectors."""
        return self._field('vector')

    @property
    def min_orders(self) -> int:
        """Successive stable orders of an automatically selected pole."""
        return self._field('min_orders')


class StageMesh(Result):
    """One stage's mesh."""

    @property
    def stage(self) -> str:
        """The stage."""
        return self._field('stage')

    @property
    def mesh(self) -> str:
        """Which mesh."""
        return self._field('mesh')

    @property
    def mesh_hz(self) -> float:
        """Mesh frequency, Hz."""
        return self._field('mesh_hz')

    @property
    def planet_spin_rpm(self) -> Optional[float]:
        """Planet spin relative to the carrier, rpm (planetary stages)."""
        return self._field('planet_spin_rpm')

    @property
    def planet_pass_hz(self) -> Optional[float]:
        """Planet-pass frequency N·|Ω_c − Ω_fixed|/60, Hz (planetary stages)."""
        return self._field('planet_pass_hz')


class SteadyMeshForce(Result):
    """f(t) = F·sin(h·ω_m·t + φ), the elastic force of one mesh: k times its deflection b·x plus its error."""

    @property
    def mesh(self) -> Literal["sun_planet", "ring_planet"]:
        """Which mesh."""
        return self._field('mesh')

    @property
    def planet(self) -> int:
        """Its planet (1-based)."""
        return self._field('planet')

    @property
    def harmonic(self) -> int:
        """The mesh harmonic h."""
        return self._field('harmonic')

    @property
    def amplitude_n(self) -> float:
        """Amplitude F, N."""
        return self._field('amplitude_n')

    @property
    def phase_rad(self) -> float:
        """Phase φ, rad."""
        return self._field('phase_rad')


class SteadyState(Result):
    """x(t) = A·sin(h·ω_m·t + φ) of one coordinate."""

    @property
    def coordinate(self) -> str:
        """`body.dir`."""
        return self._field('coordinate')

    @property
    def body(self) -> str:
        """The body."""
        return self._field('body')

    @property
    def dir(self) -> str:
        """The direction."""
        return self._field('dir')

    @property
    def harmonic(self) -> int:
        """The mesh harmonic h."""
        return self._field('harmonic')

    @property
    def frequency_hz(self) -> float:
        """h·f_m, Hz."""
        return self._field('frequency_hz')

    @property
    def amplitude_m(self) -> float:
        """Amplitude A, m."""
        return self._field('amplitude_m')

    @property
    def phase_rad(self) -> float:
        """Phase φ, rad."""
        return self._field('phase_rad')

    @property
    def acceleration_amplitude_m_s2(self) -> float:
        """(h·ω_m)²·A, m/s²."""
        return self._field('acceleration_amplitude_m_s2')


class Subset(Result):
    """ε with a subset of the measured frequencies."""

    @property
    def subset(self) -> np.ndarray:
        """Measured frequencies used (1-based)."""
        return self._field('subset')

    @property
    def objective(self) -> np.ndarray:
        """ε at each grid value."""
        return self._field('objective')


class SweepPoint(Result):
    """The closed-loop poles at one speed."""

    @property
    def speed_rpm(self) -> float:
        """Carrier speed, rpm."""
        return self._field('speed_rpm')

    @property
    def poles(self) -> np.ndarray:
        """Poles [Re, Im]."""
        return self._field('poles')


class TachoResult(Result):
    """The tacho."""

    @property
    def channel(self) -> str:
        """Channel."""
        return self._field('channel')

    @property
    def kind(self) -> Literal["pulses", "speed"]:
        """Pulses or a speed."""
        return self._field('kind')

    @property
    def pulses_per_rev(self) -> int:
        """Pulses per revolution (of a speed channel: the virtual pulses of its integrated angle)."""
        return self._field('pulses_per_rev')

    @property
    def level(self) -> Optional[float]:
        """Trigger level (a pulse tacho)."""
        return self._field('level')

    @property
    def pulses(self) -> int:
        """Pulses found."""
        return self._field('pulses')

    @property
    def revolutions(self) -> int:
        """Whole revolutions tracked."""
        return self._field('revolutions')


class TeResult(Result):
    """The transmission error as applied."""

    @property
    def amplitude_m(self) -> float:
        """Amplitude, m."""
        return self._field('amplitude_m')

    @property
    def meshes(self) -> list:
        """The meshes carrying it."""
        return self._field('meshes')

    @property
    def planets(self) -> np.ndarray:
        """The planets carrying it."""
        return self._field('planets')

    @property
    def phasing(self) -> Literal["in_phase", "mesh"]:
        """How the planets are phased."""
        return self._field('phasing')


class TeethResult(Result):
    """Numbers of teeth."""

    @property
    def sun(self) -> int:
        """Sun."""
        return self._field('sun')

    @property
    def planet(self) -> int:
        """Planet."""
        return self._field('planet')

    @property
    def ring(self) -> int:
        """Ring."""
        return self._field('ring')


class Threshold(Result):
    """One indicator's threshold."""

    @property
    def indicator(self) -> str:
        """The indicator."""
        return self._field('indicator')

    @property
    def baseline_mean(self) -> float:
        """Mean over the baseline's blocks."""
        return self._field('baseline_mean')

    @property
    def baseline_sd(self) -> float:
        """Standard deviation over them."""
        return self._field('baseline_sd')

    @property
    def threshold(self) -> float:
        """Mean + k·σ."""
        return self._field('threshold')


class Thresholds(Result):
    """The threshold speeds."""

    @property
    def search_to_rpm(self) -> float:
        """The search ran from 0 to this speed, rpm."""
        return self._field('search_to_rpm')

    @property
    def search_step_rpm(self) -> float:
        """Its scan step, rpm (refined by bisection to 0.01 rpm)."""
        return self._field('search_step_rpm')

    @property
    def first_oscillatory_instability_rpm(self) -> Optional[float]:
        """The lowest speed with a growing complex pole, rpm (null: none up to `search_to_rpm`)."""
        return self._field('first_oscillatory_instability_rpm')

    @property
    def first_divergence_rpm(self) -> Optional[float]:
        """The lowest speed with a growing real pole, rpm (null: none up to `search_to_rpm`)."""
        return self._field('first_divergence_rpm')


class TimeDomain(Result):
    """The response from rest."""

    @property
    def duration_s(self) -> float:
        """Simulated time, s."""
        return self._field('duration_s')

    @property
    def sample_rate_hz(self) -> float:
        """Output sample rate, Hz."""
        return self._field('sample_rate_hz')

    @property
    def fit_from_s(self) -> float:
        """The steady amplitude is fitted from this time on, s."""
        return self._field('fit_from_s')

    @property
    def fit_fraction(self) -> float:
        """The fraction of the record fitted."""
        return self._field('fit_fraction')

    @property
    def hysteretic_equivalent_viscous_at_rad_s(self) -> Optional[float]:
        """The frequency at which hysteretic damping is integrated as viscous K_h/ω, rad/s."""
        return self._field('hysteretic_equivalent_viscous_at_rad_s')

    @property
    def unstable_poles(self) -> "Records[GrowingPole]":
        """The growing poles of the model at this operating point."""
        return self._field('unstable_poles', GrowingPole, 'many')

    @property
    def amplitude_after_transient_m(self) -> np.ndarray:
        """The time-domain amplitude of each entry of `amplitudes`, m (null where it diverges)."""
        return self._field('amplitude_after_transient_m')

    @property
    def amplitudes(self) -> "Records[Amplitude]":
        """Steady-state against time-domain amplitude."""
        return self._field('amplitudes', Amplitude, 'many')

    @property
    def psd(self) -> "Psd":
        """Welch PSDs of the accelerations."""
        return self._field('psd', Psd, 'one')

    @property
    def write_recording(self) -> bool:
        """Whether the accelerations are written as a recording."""
        return self._field('write_recording')


class Torques(Result):
    """Torques, N·m (equilibrium and power balance, lossless)."""

    @property
    def carrier(self) -> float:
        """Carrier."""
        return self._field('carrier')

    @property
    def sun(self) -> float:
        """Sun."""
        return self._field('sun')

    @property
    def ring(self) -> float:
        """Ring."""
        return self._field('ring')


class TrackedMode(Result):
    """One mode tracked across speed."""

    @property
    def frequency_hz_at_0(self) -> Optional[float]:
        """Its natural frequency at the first speed, Hz."""
        return self._field('frequency_hz_at_0')

    @property
    def type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Its Lin & Parker type at the first speed."""
        return self._field('type')

    @property
    def stage(self) -> Optional[str]:
        """On a train: the stage a translational or planet mode is confined to."""
        return self._field('stage')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Its natural frequency at each speed, Hz."""
        return self._field('frequencies_hz')

    @property
    def damping_ratio(self) -> np.ndarray:
        """Its damping ratio ζ = −Re(s)/|s| at each speed."""
        return self._field('damping_ratio')

    @property
    def stability(self) -> list:
        """How its pole behaves at each speed."""
        return self._field('stability')

    @property
    def real_pole(self) -> list[bool]:
        """Whether its pole pair is real at each speed (no oscillation, so no damping ratio to show)."""
        return self._field('real_pole')


class TrainMode(Result):
    """One mode of the train."""

    @property
    def number(self) -> int:
        """1-based, in frequency order."""
        return self._field('number')

    @property
    def frequency_hz(self) -> float:
        """Natural frequency, Hz."""
        return self._field('frequency_hz')

    @property
    def damping_ratio(self) -> float:
        """Damping ratio ζ (−1 for a divergent real pair)."""
        return self._field('damping_ratio')

    @property
    def type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """Rotational (the train twists), translational or planet (confined to `stage`), or mixed."""
        return self._field('type')

    @property
    def stage(self) -> Optional[str]:
        """The planetary stage a translational or planet mode is confined to."""
        return self._field('stage')

    @property
    def multiplicity(self) -> int:
        """How many modes share the frequency."""
        return self._field('multiplicity')

    @property
    def kinetic_energy(self) -> np.ndarray:
        """Kinetic energy share of each group (`groups`), summing to 1."""
        return self._field('kinetic_energy')

    @property
    def strain_energy(self) -> np.ndarray:
        """Strain energy share of each element (`elements`), summing to 1 (all 0 for a rigid-body mode)."""
        return self._field('strain_energy')


class TrainSpeeds(Result):
    """The members' speeds, rpm."""

    @property
    def carrier(self) -> float:
        """Carrier."""
        return self._field('carrier')

    @property
    def sun(self) -> float:
        """Sun."""
        return self._field('sun')

    @property
    def ring(self) -> float:
        """Ring."""
        return self._field('ring')


class UnstablePole(Result):
    """A growing pole."""

    @property
    def speed_rpm(self) -> float:
        """Carrier speed, rpm."""
        return self._field('speed_rpm')

    @property
    def pole(self) -> np.ndarray:
        """The pole [Re(s) 1/s, Im(s) rad/s]."""
        return self._field('pole')

    @property
    def kind(self) -> Literal["divergence (real pole)", "flutter (oscillatory)"]:
        """How it grows."""
        return self._field('kind')

    @property
    def mode_type(self) -> Literal["rotational", "translational", "planet", "mixed"]:
        """The Lin & Parker type of its mode."""
        return self._field('mode_type')

    @property
    def frequency_hz(self) -> float:
        """Its frequency, Hz."""
        return self._field('frequency_hz')


class WelchResult(Result):
    """Welch's settings."""

    @property
    def window(self) -> str:
        """The window."""
        return self._field('window')

    @property
    def nperseg(self) -> int:
        """Samples per segment."""
        return self._field('nperseg')

    @property
    def noverlap(self) -> int:
        """Samples of overlap."""
        return self._field('noverlap')

    @property
    def detrend(self) -> str:
        """`constant` or `none`."""
        return self._field('detrend')

    @property
    def scaling(self) -> str:
        """Always `density`."""
        return self._field('scaling')

    @property
    def onesided(self) -> bool:
        """Always true."""
        return self._field('onesided')

    @property
    def sample_rate_hz(self) -> float:
        """Sample rate, Hz."""
        return self._field('sample_rate_hz')


class Window(Result):
    """A zoom window."""

    @property
    def speed_rpm(self) -> np.ndarray:
        """Speeds, rpm."""
        return self._field('speed_rpm')

    @property
    def frequency_hz(self) -> np.ndarray:
        """Frequencies, Hz."""
        return self._field('frequency_hz')


class WithinMargin(Result):
    """A mode within the margin of an observation."""

    @property
    def mode(self) -> str:
        """The mode."""
        return self._field('mode')

    @property
    def probability(self) -> Optional[float]:
        """The fraction of cases."""
        return self._field('probability')


class ModalResult(Result):
    """The results of a `modal` analysis (results.json's object of it)."""

    kind_name = 'modal'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def frame(self) -> Literal["fixed", "rotating"]:
        """The frame of the equations."""
        return self._field('frame')

    @property
    def speed_rpm(self) -> float:
        """Carrier speed, rpm."""
        return self._field('speed_rpm')

    @property
    def coriolis(self) -> bool:
        """Whether the Coriolis term is kept."""
        return self._field('coriolis')

    @property
    def solver(self) -> Literal["symmetric", "state_space"]:
        """Which eigensolver gave the modes."""
        return self._field('solver')

    @property
    def dofs(self) -> Optional[list[str]]:
        """The degrees of freedom, in the order of each shape's components (without `over`)."""
        return self._field('dofs')

    @property
    def planet_angles_deg(self) -> Optional[np.ndarray]:
        """The planets' angles, degrees (without `over`)."""
        return self._field('planet_angles_deg')

    @property
    def modes(self) -> Optional["Records[ModeResult]"]:
        """The modes in frequency order (without `over`)."""
        return self._field('modes', ModeResult, 'many')

    @property
    def radii(self) -> Optional["Radii"]:
        """The radii the geometry file places the bodies at (without `over`)."""
        return self._field('radii', Radii, 'one')

    @property
    def over(self) -> Optional["OverPath"]:
        """The parameter `over` varies."""
        return self._field('over', OverPath, 'one')

    @property
    def cases(self) -> Optional["Records[OverCase]"]:
        """One case per `over` value."""
        return self._field('cases', OverCase, 'many')

    @property
    def shapes_drawn(self) -> np.ndarray:
        """The mode numbers whose shapes are drawn."""
        return self._field('shapes_drawn')

    @property
    def shapes_case(self) -> Optional[int]:
        """With `over`: the index of the case whose shapes are drawn."""
        return self._field('shapes_case')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class FrameComparisonResult(Result):
    """The results of a `frame_comparison` analysis (results.json's object of it)."""

    kind_name = 'frame_comparison'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def speeds_rpm(self) -> np.ndarray:
        """The rotating-frame carrier speeds, rpm (0 first)."""
        return self._field('speeds_rpm')

    @property
    def modes(self) -> "Records[ComparedMode]":
        """The fixed-frame modes in order of frequency, each with its tracked rotating-frame branch."""
        return self._field('modes', ComparedMode, 'many')

    @property
    def max_relative_difference(self) -> "Records[MaxDifference]":
        """The largest |relative difference| per mode type, at each speed."""
        return self._field('max_relative_difference', MaxDifference, 'many')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class SensitivityResult(Result):
    """The results of a `sensitivity` analysis (results.json's object of it)."""

    kind_name = 'sensitivity'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def derivatives(self) -> "Records[Derivative]":
        """One per parameter and mode."""
        return self._field('derivatives', Derivative, 'many')

    @property
    def max_relative_difference_to_finite_differences(self) -> float:
        """The largest |analytic − finite difference| over the largest sensitivity to the same parameter."""
        return self._field('max_relative_difference_to_finite_differences')

    @property
    def range(self) -> Optional["Range"]:
        """The frequencies against the first parameter (with `range`)."""
        return self._field('range', Range, 'one')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class CampbellResult(Result):
    """The results of a `campbell` analysis (results.json's object of it)."""

    kind_name = 'campbell'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def frame(self) -> Literal["fixed", "rotating"]:
        """The frame of the equations."""
        return self._field('frame')

    @property
    def coriolis(self) -> bool:
        """Whether the Coriolis term Ω·G is kept."""
        return self._field('coriolis')

    @property
    def speeds_rpm(self) -> np.ndarray:
        """The carrier speeds, rpm."""
        return self._field('speeds_rpm')

    @property
    def branches(self) -> "Records[Branch]":
        """Every branch, tracked by mode shape."""
        return self._field('branches', Branch, 'many')

    @property
    def splits(self) -> "Records[Split]":
        """The repeated (or close) groups at the first speed and how they split at the last."""
        return self._field('splits', Split, 'many')

    @property
    def crossings(self) -> "Records[Crossing]":
        """Critical speeds: where an excitation line crosses a branch, by speed."""
        return self._field('crossings', Crossing, 'many')

    @property
    def table(self) -> Optional["Records[SpeedRow]"]:
        """The branches at the `table_speeds_rpm`."""
        return self._field('table', SpeedRow, 'many')

    @property
    def max_step_rpm(self) -> float:
        """The largest speed step of the tracking, rpm."""
        return self._field('max_step_rpm')

    @property
    def excitations(self) -> "Records[ExcitationLine]":
        """The excitation lines drawn."""
        return self._field('excitations', ExcitationLine, 'many')

    @property
    def zoom(self) -> Optional["Window"]:
        """The zoomed map's window."""
        return self._field('zoom', Window, 'one')

    @property
    def crossing_zoom(self) -> Optional["Window"]:
        """The window of the automatic zoom over the speeds where half of the marked critical speeds lie
within a tenth of the speed range."""
        return self._field('crossing_zoom', Window, 'one')

    @property
    def operating_range_rpm(self) -> Optional[np.ndarray]:
        """The operating speed range, rpm."""
        return self._field('operating_range_rpm')

    @property
    def mesh_frequency_per_rpm(self) -> Optional[float]:
        """The mesh frequency per rpm of carrier speed, Z_ring/60 (Hz/rpm), of the diagrams' top axis."""
        return self._field('mesh_frequency_per_rpm')

    @property
    def max_frequency_hz(self) -> Optional[float]:
        """The highest frequency of the full map, Hz."""
        return self._field('max_frequency_hz')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class DampingVsSpeedResult(Result):
    """The results of a `damping_vs_speed` analysis (results.json's object of it)."""

    kind_name = 'damping_vs_speed'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def frame(self) -> Literal["fixed", "rotating"]:
        """The frame of the equations."""
        return self._field('frame')

    @property
    def coriolis(self) -> bool:
        """Whether the Coriolis term Ω·G is kept."""
        return self._field('coriolis')

    @property
    def speeds_rpm(self) -> np.ndarray:
        """The carrier speeds, rpm."""
        return self._field('speeds_rpm')

    @property
    def modes(self) -> "Records[TrackedMode]":
        """The modes, in order of frequency at the first speed, each tracked across speed."""
        return self._field('modes', TrackedMode, 'many')

    @property
    def input(self) -> Optional[str]:
        """On a train: its input member, whose speeds `speeds_rpm` are."""
        return self._field('input')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class PoleMapResult(Result):
    """The results of a `pole_map` analysis (results.json's object of it)."""

    kind_name = 'pole_map'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def frame(self) -> Literal["fixed", "rotating"]:
        """The frame of the equations."""
        return self._field('frame')

    @property
    def coriolis(self) -> bool:
        """Whether the Coriolis term Ω·G is kept."""
        return self._field('coriolis')

    @property
    def speeds_rpm(self) -> np.ndarray:
        """The carrier speeds, rpm."""
        return self._field('speeds_rpm')

    @property
    def poles(self) -> np.ndarray:
        """Every pole [Re(s) 1/s, Im(s) rad/s] at each speed, by Im(s) then Re(s)."""
        return self._field('poles')

    @property
    def unstable(self) -> "Records[UnstablePole]":
        """The growing poles at the listed speeds."""
        return self._field('unstable', UnstablePole, 'many')

    @property
    def stability(self) -> "Thresholds":
        """The threshold speeds found by a scan and bisection."""
        return self._field('stability', Thresholds, 'one')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class FrfResult(Result):
    """The results of a `frf` analysis (results.json's object of it)."""

    kind_name = 'frf'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def frame(self) -> Literal["fixed", "rotating"]:
        """The frame of the equations."""
        return self._field('frame')

    @property
    def coriolis(self) -> bool:
        """Whether the Coriolis term Ω·G is kept."""
        return self._field('coriolis')

    @property
    def speeds_rpm(self) -> np.ndarray:
        """The carrier speeds, rpm."""
        return self._field('speeds_rpm')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """The frequencies, Hz."""
        return self._field('frequencies_hz')

    @property
    def method(self) -> list:
        """How each speed's receptances were computed."""
        return self._field('method')

    @property
    def curves(self) -> "Records[Curve]":
        """One curve per receptance asked for."""
        return self._field('curves', Curve, 'many')

    @property
    def peak_prominence_db(self) -> float:
        """The least prominence of a listed peak, dB."""
        return self._field('peak_prominence_db')

    @property
    def noise(self) -> Optional["NoiseResult"]:
        """The synthetic noise on the receptances, if any."""
        return self._field('noise', NoiseResult, 'one')

    @property
    def train_bodies(self) -> Optional[list[str]]:
        """On a train: its bodies in order, whose positions (from 1) are the UFF file's node numbers."""
        return self._field('train_bodies')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class ForcedResponseResult(Result):
    """The results of a `forced_response` analysis (results.json's object of it)."""

    kind_name = 'forced_response'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def frame(self) -> Literal["fixed", "rotating"]:
        """The frame of the equations."""
        return self._field('frame')

    @property
    def speed_rpm(self) -> float:
        """Carrier speed, rpm."""
        return self._field('speed_rpm')

    @property
    def fixed(self) -> Literal["carrier", "sun", "ring", "planet"]:
        """The fixed member."""
        return self._field('fixed')

    @property
    def speeds_rpm(self) -> "TrainSpeeds":
        """The members' speeds, rpm."""
        return self._field('speeds_rpm', TrainSpeeds, 'one')

    @property
    def mesh_frequency_hz(self) -> float:
        """Mesh frequency, Hz."""
        return self._field('mesh_frequency_hz')

    @property
    def mesh_phase_lead_cycles(self) -> Optional["Leads"]:
        """Each excited planet's mesh lead over planet 1, cycles (with `phasing: mesh`)."""
        return self._field('mesh_phase_lead_cycles', Leads, 'one')

    @property
    def force_convention(self) -> Literal["consistent", "printed"]:
        """The force vector's convention."""
        return self._field('force_convention')

    @property
    def steady_state(self) -> "Records[SteadyState]":
        """The exact steady state per coordinate and harmonic."""
        return self._field('steady_state', SteadyState, 'many')

    @property
    def steady_mesh_forces(self) -> "Records[SteadyMeshForce]":
        """The elastic force of every mesh at each harmonic, k·(b·x + e) (the consistent convention only)."""
        return self._field('steady_mesh_forces', SteadyMeshForce, 'many')

    @property
    def time_domain(self) -> Optional["TimeDomain"]:
        """The time-domain response (with `time_domain`)."""
        return self._field('time_domain', TimeDomain, 'one')

    @property
    def transmission_error(self) -> "TeResult":
        """The excitation."""
        return self._field('transmission_error', TeResult, 'one')

    @property
    def ring_mesh_sense(self) -> float:
        """The sign of Ω_c − Ω_r (ring meshes lead or lag)."""
        return self._field('ring_mesh_sense')

    @property
    def sun_mesh_sense(self) -> float:
        """The sign of Ω_c − Ω_s (sun meshes lead or lag)."""
        return self._field('sun_mesh_sense')

    @property
    def centrifugal_preload(self) -> bool:
        """Whether the pins' centrifugal preload is modelled."""
        return self._field('centrifugal_preload')

    @property
    def phasing_check(self) -> Optional["Records[PhasingCheck]"]:
        """With mesh phasing on equally spaced planets that assemble, every planet excited: Parker's rule for
each harmonic and the modal forces it gives each mode family, as a check that the rule holds."""
        return self._field('phasing_check', PhasingCheck, 'many')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class KinematicsResult(Result):
    """The results of a `kinematics` analysis (results.json's object of it)."""

    kind_name = 'kinematics'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def teeth(self) -> "TeethResult":
        """The numbers of teeth."""
        return self._field('teeth', TeethResult, 'one')

    @property
    def planets(self) -> int:
        """The number of planets."""
        return self._field('planets')

    @property
    def planet_angles_deg(self) -> np.ndarray:
        """The planets' angles, degrees."""
        return self._field('planet_angles_deg')

    @property
    def fixed(self) -> Literal["carrier", "sun", "ring", "planet"]:
        """The fixed member."""
        return self._field('fixed')

    @property
    def input(self) -> "InputResult":
        """The driven member and its speed."""
        return self._field('input', InputResult, 'one')

    @property
    def output(self) -> Literal["carrier", "sun", "ring", "planet"]:
        """The output member."""
        return self._field('output')

    @property
    def speeds_rpm(self) -> "MemberSpeeds":
        """Every member's speed, rpm (signed, counter-clockwise positive)."""
        return self._field('speeds_rpm', MemberSpeeds, 'one')

    @property
    def ratios(self) -> "Ratios":
        """Speed ratios (null where the member divided by does not turn)."""
        return self._field('ratios', Ratios, 'one')

    @property
    def mesh_frequency_hz(self) -> float:
        """Mesh frequency Z_ring·|Ω_r − Ω_c|/60, Hz."""
        return self._field('mesh_frequency_hz')

    @property
    def planet_pass_frequency_hz(self) -> float:
        """Planet-pass frequency at a fixed transducer N·|Ω_c|/60, Hz."""
        return self._field('planet_pass_frequency_hz')

    @property
    def planet_pass_relative_to_ring_hz(self) -> float:
        """Planet-pass frequency relative to the ring N·|Ω_r − Ω_c|/60, Hz."""
        return self._field('planet_pass_relative_to_ring_hz')

    @property
    def checks(self) -> "Checks":
        """Tooth-count, assembly and phasing checks."""
        return self._field('checks', Checks, 'one')

    @property
    def sidebands(self) -> "Records[Harmonic]":
        """Mesh harmonics and their sidebands."""
        return self._field('sidebands', Harmonic, 'many')

    @property
    def phasing_rules(self) -> Optional["Records[PhasingRule]"]:
        """Which mode families each mesh harmonic can excite (equally spaced planets that assemble; see
[`phasing_rule`])."""
        return self._field('phasing_rules', PhasingRule, 'many')

    @property
    def sideband_orders(self) -> int:
        """The sideband orders k listed (1…k)."""
        return self._field('sideband_orders')

    @property
    def torques_nm(self) -> Optional["Torques"]:
        """Torques, N·m (with `input_power_w`)."""
        return self._field('torques_nm', Torques, 'one')

    @property
    def powers_w(self) -> Optional["Powers"]:
        """Input and output power, W (with `input_power_w`)."""
        return self._field('powers_w', Powers, 'one')

    @property
    def module_mm(self) -> Optional[float]:
        """The gear module, mm (with `gear.module_mm`)."""
        return self._field('module_mm')

    @property
    def contact_ratio(self) -> Optional["ContactRatios"]:
        """Transverse contact ratios (with `gear.module_mm`)."""
        return self._field('contact_ratio', ContactRatios, 'one')

    @property
    def diameters_mm(self) -> Optional["Records[Diameters]"]:
        """Diameters (with `gear.module_mm`)."""
        return self._field('diameters_mm', Diameters, 'many')

    @property
    def planet_centre_radius_mm(self) -> Optional[float]:
        """The planet centre circle's radius, mm (with `gear.module_mm`)."""
        return self._field('planet_centre_radius_mm')

    @property
    def circular_pitch_mm(self) -> Optional[float]:
        """The circular pitch πm, mm (with `gear.module_mm`)."""
        return self._field('circular_pitch_mm')

    @property
    def operating_points(self) -> "Records[OperatingPoint]":
        """Measured operating points and the mesh frequencies eq. 6.1 gives for them."""
        return self._field('operating_points', OperatingPoint, 'many')

    @property
    def mesh_line(self) -> np.ndarray:
        """Eq. 6.1 as a line: mesh frequency against carrier speed."""
        return self._field('mesh_line')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class ParametricStabilityResult(Result):
    """The results of a `parametric_stability` analysis (results.json's object of it)."""

    kind_name = 'parametric_stability'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def waveform(self) -> Literal["rectangular", "sine", "fourier"]:
        """The waveform."""
        return self._field('waveform')

    @property
    def contact_ratio(self) -> np.ndarray:
        """Contact ratios used (sun–planet, ring–planet)."""
        return self._field('contact_ratio')

    @property
    def phasing(self) -> Literal["in_phase", "mesh"]:
        """The phasing of the chart."""
        return self._field('phasing')

    @property
    def damped(self) -> bool:
        """Whether damping was kept."""
        return self._field('damped')

    @property
    def meshes(self) -> "Records[MeshPhase]":
        """Every mesh's phase (lead over planet 1's sun mesh, fraction of a cycle)."""
        return self._field('meshes', MeshPhase, 'many')

    @property
    def modes(self) -> "Records[MeanMode]":
        """The mean system's elastic natural frequencies, Hz, with their types (the modes the regions name)."""
        return self._field('modes', MeanMode, 'many')

    @property
    def mesh_frequency_hz(self) -> np.ndarray:
        """Mesh frequencies, Hz."""
        return self._field('mesh_frequency_hz')

    @property
    def carrier_rpm(self) -> Optional[np.ndarray]:
        """The carrier speeds of those mesh frequencies, rpm (with `carrier_rpm`)."""
        return self._field('carrier_rpm')

    @property
    def variation(self) -> np.ndarray:
        """Peak-to-peak variations over the mean."""
        return self._field('variation')

    @property
    def chart(self) -> list:
        """The chart with the spec's phasing: one row per variation, one entry per mesh frequency."""
        return self._field('chart')

    @property
    def in_phase_chart(self) -> Optional[list]:
        """The same chart with every planet in phase (with `compare_in_phase`)."""
        return self._field('in_phase_chart')

    @property
    def regions(self) -> "Records[Region]":
        """The unstable regions at the largest variation, with the modes they involve."""
        return self._field('regions', Region, 'many')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class MeshForcesResult(Result):
    """The results of a `mesh_forces` analysis (results.json's object of it)."""

    kind_name = 'mesh_forces'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def waveform(self) -> Literal["rectangular", "sine", "fourier"]:
        """The stiffness waveform."""
        return self._field('waveform')

    @property
    def variation(self) -> float:
        """Peak-to-peak stiffness variation over the mean."""
        return self._field('variation')

    @property
    def separation(self) -> bool:
        """Whether the teeth may separate."""
        return self._field('separation')

    @property
    def backlash_m(self) -> Optional[float]:
        """Backlash, m (none: the back flanks never touch)."""
        return self._field('backlash_m')

    @property
    def transmission_error_m(self) -> float:
        """Transmission error amplitude, m."""
        return self._field('transmission_error_m')

    @property
    def sun_ring_phase(self) -> float:
        """The ring meshes' phase behind the sun meshes, cycles."""
        return self._field('sun_ring_phase')

    @property
    def static_force_per_nm(self) -> np.ndarray:
        """Static mesh force per N·m of input torque (sun–planet, ring–planet, the mean over planets), N."""
        return self._field('static_force_per_nm')

    @property
    def points(self) -> "Records[PointResult]":
        """The points, speeds in the outer and torques in the inner order."""
        return self._field('points', PointResult, 'many')

    @property
    def separation_onset(self) -> "Records[Onset]":
        """Per carrier speed with several torques: up to which torque the teeth separate."""
        return self._field('separation_onset', Onset, 'many')

    @property
    def history(self) -> "History":
        """The mesh forces over the last cycles at one point: where the teeth only just separate (the largest
torque with separation), or the largest dynamic factor where they never separate."""
        return self._field('history', History, 'one')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class PolePlacementResult(Result):
    """The results of a `pole_placement` analysis (results.json's object of it)."""

    kind_name = 'pole_placement'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def cases(self) -> "Records[Case]":
        """One case per speed."""
        return self._field('cases', Case, 'many')

    @property
    def speed_sweep(self) -> Optional["Records[SweepPoint]"]:
        """The closed-loop poles against speed at the first case's gains."""
        return self._field('speed_sweep', SweepPoint, 'many')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class ActuatorComparisonResult(Result):
    """The results of a `actuator_comparison` analysis (results.json's object of it)."""

    kind_name = 'actuator_comparison'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def candidates(self) -> "Records[Candidate]":
        """One per candidate, in spec order."""
        return self._field('candidates', Candidate, 'many')

    @property
    def ranking(self) -> np.ndarray:
        """Candidate indices, best first."""
        return self._field('ranking')

    @property
    def recommended(self) -> str:
        """The best candidate's actuators."""
        return self._field('recommended')

    @property
    def rank_by(self) -> str:
        """The ranking metric in words."""
        return self._field('rank_by')

    @property
    def ranked_by(self) -> Literal["peak_force", "active_power", "mean_square_force"]:
        """The ranking metric."""
        return self._field('ranked_by')

    @property
    def assign_poles(self) -> list[str]:
        """The poles assigned with every candidate."""
        return self._field('assign_poles')

    @property
    def frequencies_rad_s(self) -> np.ndarray:
        """The frequencies of the effort, rad/s."""
        return self._field('frequencies_rad_s')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class SpectraResult(Result):
    """The results of a `spectra` analysis (results.json's object of it)."""

    kind_name = 'spectra'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """The frequencies of the first recording's PSDs, Hz."""
        return self._field('frequencies_hz')

    @property
    def welch(self) -> "WelchResult":
        """The Welch settings (of the first recording)."""
        return self._field('welch', WelchResult, 'one')

    @property
    def recordings(self) -> "Records[RecordingPsd]":
        """One per recording."""
        return self._field('recordings', RecordingPsd, 'many')

    @property
    def channels(self) -> list[str]:
        """The channels analysed, in order."""
        return self._field('channels')

    @property
    def markers(self) -> "Records[Marker]":
        """Frequencies marked on the plots: the first recording's rotation, mesh and harmonics, and the model's
natural frequencies labelled n1, n2, … (with several recordings each marks its own as ▽ on its curve)."""
        return self._field('markers', Marker, 'many')

    @property
    def max_frequency_hz(self) -> float:
        """The plots' upper frequency, Hz."""
        return self._field('max_frequency_hz')

    @property
    def log_frequency(self) -> bool:
        """Whether the plots' frequency axis is logarithmic."""
        return self._field('log_frequency')

    @property
    def units(self) -> Optional["ShownUnits"]:
        """The units the PSDs and levels are in (`units:`); none: the recordings' SI values, dB re 1 unit²/Hz."""
        return self._field('units', ShownUnits, 'one')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class PcaResult(Result):
    """The results of a `pca` analysis (results.json's object of it)."""

    kind_name = 'pca'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def recording(self) -> str:
        """The recording."""
        return self._field('recording')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """The frequencies, Hz."""
        return self._field('frequencies_hz')

    @property
    def channels(self) -> list[str]:
        """The channels, in order."""
        return self._field('channels')

    @property
    def eigenvalues(self) -> np.ndarray:
        """Per frequency, the eigenvalues in descending order, unit²/Hz."""
        return self._field('eigenvalues')

    @property
    def virtual_coherence(self) -> np.ndarray:
        """virtual_coherence[channel][component][frequency]."""
        return self._field('virtual_coherence')

    @property
    def eigenvector_abs(self) -> np.ndarray:
        """eigenvector_abs[component][channel][frequency]."""
        return self._field('eigenvector_abs')

    @property
    def bands(self) -> "Records[Band]":
        """The band summaries."""
        return self._field('bands', Band, 'many')

    @property
    def nperseg(self) -> int:
        """Samples per Welch segment."""
        return self._field('nperseg')

    @property
    def resolution_hz(self) -> float:
        """Frequency resolution, Hz."""
        return self._field('resolution_hz')

    @property
    def markers(self) -> "Records[Marker]":
        """Frequencies marked on the plots."""
        return self._field('markers', Marker, 'many')

    @property
    def max_frequency_hz(self) -> float:
        """The plots' upper frequency, Hz."""
        return self._field('max_frequency_hz')

    @property
    def noise_floor(self) -> float:
        """The noise floor: the median over frequency of the smallest eigenvalue, unit²/Hz."""
        return self._field('noise_floor')

    @property
    def noise_floor_db(self) -> float:
        """A component's coherence and eigenvector are drawn where its eigenvalue is this many dB above the
noise floor (0: everywhere)."""
        return self._field('noise_floor_db')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class FrfEstimateResult(Result):
    """The results of a `frf_estimate` analysis (results.json's object of it)."""

    kind_name = 'frf_estimate'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def mode(self) -> str:
        """`impact` (triggered or one record per recording) or `continuous` (Welch segments)."""
        return self._field('mode')

    @property
    def sample_rate_hz(self) -> float:
        """Sample rate, Hz."""
        return self._field('sample_rate_hz')

    @property
    def record_samples(self) -> int:
        """Samples per record."""
        return self._field('record_samples')

    @property
    def resolution_hz(self) -> float:
        """Frequency resolution, Hz."""
        return self._field('resolution_hz')

    @property
    def records(self) -> "Records[RecordInfo]":
        """Every record found, accepted or not."""
        return self._field('records', RecordInfo, 'many')

    @property
    def averages(self) -> int:
        """Records averaged."""
        return self._field('averages')

    @property
    def measure(self) -> Literal["displacement", "velocity", "acceleration"]:
        """What the responses measure."""
        return self._field('measure')

    @property
    def output(self) -> Literal["receptance", "mobility", "accelerance"]:
        """What the FRFs are given as."""
        return self._field('output')

    @property
    def estimator(self) -> Literal["h1", "h2", "hv"]:
        """The estimator passed on."""
        return self._field('estimator')

    @property
    def force_window_s(self) -> Optional[float]:
        """Force window, s after the trigger."""
        return self._field('force_window_s')

    @property
    def exponential_window_s(self) -> Optional[float]:
        """Exponential window time constant, s."""
        return self._field('exponential_window_s')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """The frequencies, Hz."""
        return self._field('frequencies_hz')

    @property
    def frfs(self) -> "Records[Frf]":
        """One per response and reference."""
        return self._field('frfs', Frf, 'many')

    @property
    def multiple_coherence(self) -> np.ndarray:
        """Multiple coherence per response (several references only)."""
        return self._field('multiple_coherence')

    @property
    def example(self) -> Optional["ExampleRecord"]:
        """The first averaged impact record (impact mode only)."""
        return self._field('example', ExampleRecord, 'one')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class RunUpResult(Result):
    """The results of a `run_up` analysis (results.json's object of it)."""

    kind_name = 'run_up'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def recording(self) -> str:
        """The recording."""
        return self._field('recording')

    @property
    def tacho(self) -> "TachoResult":
        """The tacho and what it gave."""
        return self._field('tacho', TachoResult, 'one')

    @property
    def speed(self) -> "Speed":
        """The carrier's speed at each revolution's first pulse."""
        return self._field('speed', Speed, 'one')

    @property
    def samples_per_rev(self) -> int:
        """Samples per revolution of the angle resampling."""
        return self._field('samples_per_rev')

    @property
    def block_revolutions(self) -> int:
        """Revolutions in each order-tracking block."""
        return self._field('block_revolutions')

    @property
    def orders(self) -> "Records[OrderCut]":
        """The order cuts."""
        return self._field('orders', OrderCut, 'many')

    @property
    def crossings(self) -> "Records[Crossing2]":
        """Each tracked order's crossings with the model's natural frequencies in the speed range."""
        return self._field('crossings', Crossing2, 'many')

    @property
    def map(self) -> "SpeedMap":
        """The speed–frequency map."""
        return self._field('map', SpeedMap, 'one')

    @property
    def order_map(self) -> "OrderMap":
        """The speed–order map (order spectra of the blocks)."""
        return self._field('order_map', OrderMap, 'one')

    @property
    def model_hz(self) -> np.ndarray:
        """The model's undamped natural frequencies (fixed frame), Hz."""
        return self._field('model_hz')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class ConditionMonitoringResult(Result):
    """The results of a `condition_monitoring` analysis (results.json's object of it)."""

    kind_name = 'condition_monitoring'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def channel(self) -> str:
        """The channel."""
        return self._field('channel')

    @property
    def average(self) -> str:
        """The averaged member."""
        return self._field('average')

    @property
    def mesh_cycles_per_rev(self) -> int:
        """Mesh cycles a revolution of the average (the member's teeth)."""
        return self._field('mesh_cycles_per_rev')

    @property
    def samples_per_rev(self) -> int:
        """Samples a revolution of the average."""
        return self._field('samples_per_rev')

    @property
    def shaft_orders(self) -> int:
        """Shaft orders counted as regular."""
        return self._field('shaft_orders')

    @property
    def threshold_sigma(self) -> float:
        """The thresholds' number of standard deviations."""
        return self._field('threshold_sigma')

    @property
    def baseline(self) -> list[str]:
        """The baseline recordings."""
        return self._field('baseline')

    @property
    def blocks(self) -> int:
        """Blocks of each baseline recording."""
        return self._field('blocks')

    @property
    def block_revolutions(self) -> int:
        """Revolutions of each block."""
        return self._field('block_revolutions')

    @property
    def thresholds(self) -> "Records[Threshold]":
        """The thresholds."""
        return self._field('thresholds', Threshold, 'many')

    @property
    def coverage(self) -> Optional["Coverage"]:
        """A planet's average: which of its teeth it covers."""
        return self._field('coverage', Coverage, 'one')

    @property
    def indicator_pca(self) -> "IndicatorPca":
        """Principal components of the blocks' standardised indicators."""
        return self._field('indicator_pca', IndicatorPca, 'one')

    @property
    def sidebands(self) -> "Records[Sideband]":
        """The lines about the mesh harmonics a healthy gear shows at a fixed sensor."""
        return self._field('sidebands', Sideband, 'many')

    @property
    def fault_frequencies(self) -> "Records[FaultFrequency]":
        """The gear's characteristic frequencies at the first recording's speed."""
        return self._field('fault_frequencies', FaultFrequency, 'many')

    @property
    def recordings(self) -> "Records[RecordingResult]":
        """Each recording."""
        return self._field('recordings', RecordingResult, 'many')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class ModalParametersResult(Result):
    """The results of a `modal_parameters` analysis (results.json's object of it)."""

    kind_name = 'modal_parameters'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def modes(self) -> "Records[BandFit]":
        """One per band."""
        return self._field('modes', BandFit, 'many')

    @property
    def exponential_window_s(self) -> Optional[float]:
        """The exponential window of an estimated FRF, s, whose added loss factor 2/(τ·ω_r) is taken out of
each mode's (the circle and the modal constant are the windowed FRF's)."""
        return self._field('exponential_window_s')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class BearingStiffnessResult(Result):
    """The results of a `bearing_stiffness` analysis (results.json's object of it)."""

    kind_name = 'bearing_stiffness'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def stiffness_n_per_m(self) -> float:
        """Stiffness k, N/m."""
        return self._field('stiffness_n_per_m')

    @property
    def mass_kg(self) -> float:
        """Effective mass m, kg."""
        return self._field('mass_kg')

    @property
    def loss_factor(self) -> float:
        """Loss factor η."""
        return self._field('loss_factor')

    @property
    def natural_frequency_hz(self) -> float:
        """√(k/m)/2π, Hz (0 without a mass line)."""
        return self._field('natural_frequency_hz')

    @property
    def mean_receptance_stiffness_n_per_m(self) -> float:
        """The thesis's estimate: 1 / mean |H| over the stiffness band, N/m."""
        return self._field('mean_receptance_stiffness_n_per_m')

    @property
    def stiffness_band_hz(self) -> np.ndarray:
        """The stiffness band, Hz."""
        return self._field('stiffness_band_hz')

    @property
    def mass_band_hz(self) -> Optional[np.ndarray]:
        """The mass band, Hz."""
        return self._field('mass_band_hz')

    @property
    def points_fitted(self) -> int:
        """FRF points in the fit."""
        return self._field('points_fitted')

    @property
    def complex(self) -> bool:
        """Whether the FRF is complex (else magnitudes only)."""
        return self._field('complex')

    @property
    def exponential_window_s(self) -> Optional[float]:
        """The exponential window of an estimated FRF, s: its added loss factor 2/(τ·ω) is taken out of η."""
        return self._field('exponential_window_s')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """The measured frequencies, Hz."""
        return self._field('frequencies_hz')

    @property
    def measured_db(self) -> np.ndarray:
        """Measured magnitude, dB re 1 m/N."""
        return self._field('measured_db')

    @property
    def model_db(self) -> np.ndarray:
        """The SDOF model's magnitude, dB re 1 m/N."""
        return self._field('model_db')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class ModalIdentificationResult(Result):
    """The results of a `modal_identification` analysis (results.json's object of it)."""

    kind_name = 'modal_identification'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def band_hz(self) -> np.ndarray:
        """The band, Hz."""
        return self._field('band_hz')

    @property
    def max_order(self) -> int:
        """The highest model order."""
        return self._field('max_order')

    @property
    def stability(self) -> "StabilityUsed":
        """The stability tolerances: frequency, damping (relative), vector (1 − MAC), and the least number of
successive stable orders of an automatically selected pole."""
        return self._field('stability', StabilityUsed, 'one')

    @property
    def references(self) -> list[str]:
        """The reference names."""
        return self._field('references')

    @property
    def weighting(self) -> Literal["magnitude", "rms"]:
        """The weighting of the fit."""
        return self._field('weighting')

    @property
    def selection(self) -> Literal["automatic", "listed", "clusters"]:
        """How the poles were selected."""
        return self._field('selection')

    @property
    def selected_order(self) -> Optional[int]:
        """The order the automatic selection took its poles at."""
        return self._field('selected_order')

    @property
    def diagram(self) -> "Records[DiagramPole]":
        """Every physical pole of every order (the stabilisation diagram)."""
        return self._field('diagram', DiagramPole, 'many')

    @property
    def frequencies_hz(self) -> np.ndarray:
        """The frequencies of the band, Hz."""
        return self._field('frequencies_hz')

    @property
    def summed_frf_db(self) -> np.ndarray:
        """The sum of the FRFs' magnitudes over channels and references, dB re 1 m/N (drawn behind the diagram)."""
        return self._field('summed_frf_db')

    @property
    def modes(self) -> "Records[IdentifiedMode]":
        """The identified modes, ascending in frequency."""
        return self._field('modes', IdentifiedMode, 'many')

    @property
    def channels(self) -> "Records[ChannelFit]":
        """One per FRF: its residuals, the fit error and the measured and synthesised curves."""
        return self._field('channels', ChannelFit, 'many')

    @property
    def model(self) -> Optional["ModelComparison"]:
        """The identified modes against the model's (when every channel names its coordinate and the spec has
a gear)."""
        return self._field('model', ModelComparison, 'one')

    @property
    def warning(self) -> Optional[str]:
        """Why no mode was identified, when the automatic selection found no pole stable enough (the diagram
is still drawn and the run goes on)."""
        return self._field('warning')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class MacResult(Result):
    """The results of a `mac` analysis (results.json's object of it)."""

    kind_name = 'mac'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def weighting(self) -> Literal["none", "mass"]:
        """How the components are weighted."""
        return self._field('weighting')

    @property
    def sensors(self) -> "Records[SensorResult]":
        """The sensor coordinates, in order."""
        return self._field('sensors', SensorResult, 'many')

    @property
    def modes(self) -> "Records[ModeResult2]":
        """The modes compared, in order of frequency."""
        return self._field('modes', ModeResult2, 'many')

    @property
    def mac(self) -> np.ndarray:
        """`mac[i][j]` of modes i + 1 and j + 1 at the sensors."""
        return self._field('mac')

    @property
    def threshold(self) -> float:
        """The MAC at and above which two modes look alike."""
        return self._field('threshold')

    @property
    def alike(self) -> "Records[Alike]":
        """The pairs of distinct modes that look alike at the sensors."""
        return self._field('alike', Alike, 'many')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class FitResult(Result):
    """The results of a `fit` analysis (results.json's object of it)."""

    kind_name = 'fit'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def parameters(self) -> "Records[FittedParameter]":
        """The parameters at the minimum."""
        return self._field('parameters', FittedParameter, 'many')

    @property
    def objective(self) -> float:
        """ε = Σ(ω_exp − ω_pred)²/ω_pred² at the minimum."""
        return self._field('objective')

    @property
    def residuals(self) -> "Records[Residual]":
        """Measured against predicted frequencies at the minimum."""
        return self._field('residuals', Residual, 'many')

    @property
    def decade_grid(self) -> Optional["DecadeGrid"]:
        """The best power of ten (one log-scaled parameter)."""
        return self._field('decade_grid', DecadeGrid, 'one')

    @property
    def model_frequencies_hz(self) -> np.ndarray:
        """Model frequencies up to 1.5× the highest measured one at the fit, Hz."""
        return self._field('model_frequencies_hz')

    @property
    def evaluated(self) -> Optional["Records[Evaluated]"]:
        """The pairings at the `evaluate_at` values."""
        return self._field('evaluated', Evaluated, 'many')

    @property
    def curve(self) -> Optional["Curve2"]:
        """ε over the grid (one parameter)."""
        return self._field('curve', Curve2, 'one')

    @property
    def ring_removed(self) -> bool:
        """Whether the ring is removed from the model (thesis 4.5)."""
        return self._field('ring_removed')

    @property
    def paired_by_modes(self) -> bool:
        """Whether measured frequencies are paired by mode number (else with the nearest prediction)."""
        return self._field('paired_by_modes')

    @property
    def paired_by_mac(self) -> bool:
        """Whether the mode numbers come from pairing identified shapes with the model's by MAC (at the
starting parameters)."""
        return self._field('paired_by_mac')

    @property
    def grid_points(self) -> int:
        """Grid points per parameter."""
        return self._field('grid_points')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class ValidationResult(Result):
    """The results of a `validation` analysis (results.json's object of it)."""

    kind_name = 'validation'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def rows(self) -> "Records[Row]":
        """One row per predicted mode."""
        return self._field('rows', Row, 'many')

    @property
    def mean_difference_percent(self) -> float:
        """The mean |difference| over the measured modes, %."""
        return self._field('mean_difference_percent')

    @property
    def receptances(self) -> "Records[Overlaid]":
        """The measured receptances beside the model's."""
        return self._field('receptances', Overlaid, 'many')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class StudyResult(Result):
    """The results of a `study` analysis (results.json's object of it)."""

    kind_name = 'study'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def samples(self) -> int:
        """Random samples per grid combination."""
        return self._field('samples')

    @property
    def cases(self) -> int:
        """Cases in all."""
        return self._field('cases')

    @property
    def seed(self) -> int:
        """The random seed."""
        return self._field('seed')

    @property
    def frame(self) -> Literal["fixed", "rotating"]:
        """The frame of every case's modes."""
        return self._field('frame')

    @property
    def parameters(self) -> "Records[Parameter]":
        """The varied parameters."""
        return self._field('parameters', Parameter, 'many')

    @property
    def margin(self) -> float:
        """The resonance margin (relative)."""
        return self._field('margin')

    @property
    def modes(self) -> "Records[ModeSummary]":
        """Statistics of every tracked mode."""
        return self._field('modes', ModeSummary, 'many')

    @property
    def influence(self) -> "Records[Influence]":
        """Spearman's ρ of each random parameter with each mode."""
        return self._field('influence', Influence, 'many')

    @property
    def resonance(self) -> "Records[Resonance2]":
        """The resonance risk of each mode under each harmonic."""
        return self._field('resonance', Resonance2, 'many')

    @property
    def any_mode(self) -> Optional["Records[AnyMode]"]:
        """The probability that a harmonic meets any mode."""
        return self._field('any_mode', AnyMode, 'many')

    @property
    def observed(self) -> Optional["Records[ObservedResult]"]:
        """The observed resonances and whether the model explains them."""
        return self._field('observed', ObservedResult, 'many')

    @property
    def speed_rpm(self) -> float:
        """The carrier speed of the rotating-frame cases, rpm."""
        return self._field('speed_rpm')

    @property
    def speed_range_rpm(self) -> Optional[np.ndarray]:
        """The operating range, rpm."""
        return self._field('speed_range_rpm')

    @property
    def campbell_speeds_rpm(self) -> Optional[np.ndarray]:
        """With `kind: campbell`: the swept carrier speeds, rpm (the modes are tracked over them; `modes`
gives each branch at the first)."""
        return self._field('campbell_speeds_rpm')

    @property
    def critical_speeds(self) -> Optional["Records[CriticalSpeedSummary]"]:
        """With `kind: campbell`: per tracked branch and excitation, how often and at which speeds the line
crosses the branch inside the operating range."""
        return self._field('critical_speeds', CriticalSpeedSummary, 'many')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class TrainModalResult(Result):
    """The results of a `train_modal` analysis (results.json's object of it)."""

    kind_name = 'train_modal'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def speed_rpm(self) -> float:
        """Input speed, rpm."""
        return self._field('speed_rpm')

    @property
    def coriolis(self) -> bool:
        """Whether the Coriolis terms are kept."""
        return self._field('coriolis')

    @property
    def solver(self) -> Literal["symmetric", "state_space"]:
        """The eigensolver used."""
        return self._field('solver')

    @property
    def carrier_speed_ratios(self) -> np.ndarray:
        """Each planetary stage's carrier speed per unit input speed (the scale of its speed terms)."""
        return self._field('carrier_speed_ratios')

    @property
    def groups(self) -> list[str]:
        """The kinetic-energy groups: every stage, then every lumped inertia."""
        return self._field('groups')

    @property
    def elements(self) -> list[str]:
        """The elastic elements."""
        return self._field('elements')

    @property
    def coordinates(self) -> list[str]:
        """The coordinates, in matrix order."""
        return self._field('coordinates')

    @property
    def modes(self) -> "Records[TrainMode]":
        """The modes."""
        return self._field('modes', TrainMode, 'many')

    @property
    def energy_modes(self) -> int:
        """How many modes the energy maps show."""
        return self._field('energy_modes')

    @property
    def parallel_stages(self) -> bool:
        """Whether the train has a parallel stage (a mode that moves one is mixed: its mesh couples rotation
and translation)."""
        return self._field('parallel_stages')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class TrainCampbellResult(Result):
    """The results of a `train_campbell` analysis (results.json's object of it)."""

    kind_name = 'train_campbell'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def speeds_rpm(self) -> np.ndarray:
        """Input speeds, rpm."""
        return self._field('speeds_rpm')

    @property
    def coriolis(self) -> bool:
        """Whether the Coriolis terms are kept."""
        return self._field('coriolis')

    @property
    def max_step_rpm(self) -> float:
        """The largest tracking step, rpm."""
        return self._field('max_step_rpm')

    @property
    def branches(self) -> "Records[Branch2]":
        """Every branch."""
        return self._field('branches', Branch2, 'many')

    @property
    def excitations(self) -> "Records[Line]":
        """The excitation lines."""
        return self._field('excitations', Line, 'many')

    @property
    def crossings(self) -> "Records[Crossing3]":
        """Every crossing of a line and a branch it can excite (a stage's mesh does not excite a mode confined
to another stage)."""
        return self._field('crossings', Crossing3, 'many')

    @property
    def operating_range_rpm(self) -> Optional[np.ndarray]:
        """The operating range, rpm."""
        return self._field('operating_range_rpm')

    @property
    def margin_threshold_pct(self) -> float:
        """The risk threshold, %."""
        return self._field('margin_threshold_pct')

    @property
    def margins(self) -> "Records[Margin]":
        """Each excitation line's margin over the operating range to the branches it can excite (empty without
one)."""
        return self._field('margins', Margin, 'many')

    @property
    def max_frequency_hz(self) -> float:
        """The diagram's highest frequency, Hz."""
        return self._field('max_frequency_hz')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class TrainKinematicsResult(Result):
    """The results of a `train_kinematics` analysis (results.json's object of it)."""

    kind_name = 'train_kinematics'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def speed_rpm(self) -> float:
        """Input speed, rpm."""
        return self._field('speed_rpm')

    @property
    def input(self) -> str:
        """The input member."""
        return self._field('input')

    @property
    def output(self) -> str:
        """The output member."""
        return self._field('output')

    @property
    def total_ratio(self) -> float:
        """The total ratio i = n_in/n_out (signed: negative when the output turns against the input); a speed
increaser has |i| < 1 (the NREL 5 MW gearbox's 1 : 96.354)."""
        return self._field('total_ratio')

    @property
    def output_per_input(self) -> float:
        """Output speed per unit input speed, 1/i (signed)."""
        return self._field('output_per_input')

    @property
    def members(self) -> "Records[MemberSpeed]":
        """Every member."""
        return self._field('members', MemberSpeed, 'many')

    @property
    def meshes(self) -> "Records[StageMesh]":
        """Every mesh."""
        return self._field('meshes', StageMesh, 'many')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


class TrainForcedResponseResult(Result):
    """The results of a `train_forced_response` analysis (results.json's object of it)."""

    kind_name = 'train_forced_response'

    @property
    def id(self) -> str:
        """The analysis's id"""
        return self._field('id')

    @property
    def kind(self) -> Any:
        return self._field('kind')

    @property
    def speeds_rpm(self) -> np.ndarray:
        """Input speeds, rpm."""
        return self._field('speeds_rpm')

    @property
    def coriolis(self) -> bool:
        """Coriolis terms kept."""
        return self._field('coriolis')

    @property
    def amplitude_m(self) -> float:
        """Error amplitude E, m."""
        return self._field('amplitude_m')

    @property
    def phasing(self) -> Literal["in_phase", "mesh"]:
        """The planets' phasing."""
        return self._field('phasing')

    @property
    def excitations(self) -> "Records[Excitation]":
        """Every excitation."""
        return self._field('excitations', Excitation, 'many')

    @property
    def responses(self) -> "Records[Response]":
        """Every coordinate's response to every excitation."""
        return self._field('responses', Response, 'many')

    @property
    def mesh_forces(self) -> "Records[MeshForce]":
        """Every mesh's dynamic force under every excitation."""
        return self._field('mesh_forces', MeshForce, 'many')

    @property
    def expectations(self) -> Optional[list]:
        """(Absent from some results: then None.)"""
        return self._field('expectations')


#: The class of each kind's results.
KINDS: dict[str, type[Result]] = {
    'modal': ModalResult,
    'frame_comparison': FrameComparisonResult,
    'sensitivity': SensitivityResult,
    'campbell': CampbellResult,
    'damping_vs_speed': DampingVsSpeedResult,
    'pole_map': PoleMapResult,
    'frf': FrfResult,
    'forced_response': ForcedResponseResult,
    'kinematics': KinematicsResult,
    'parametric_stability': ParametricStabilityResult,
    'mesh_forces': MeshForcesResult,
    'pole_placement': PolePlacementResult,
    'actuator_comparison': ActuatorComparisonResult,
    'spectra': SpectraResult,
    'pca': PcaResult,
    'frf_estimate': FrfEstimateResult,
    'run_up': RunUpResult,
    'condition_monitoring': ConditionMonitoringResult,
    'modal_parameters': ModalParametersResult,
    'bearing_stiffness': BearingStiffnessResult,
    'modal_identification': ModalIdentificationResult,
    'mac': MacResult,
    'fit': FitResult,
    'validation': ValidationResult,
    'study': StudyResult,
    'train_modal': TrainModalResult,
    'train_campbell': TrainCampbellResult,
    'train_kinematics': TrainKinematicsResult,
    'train_forced_response': TrainForcedResponseResult,
}

__all__ = ['KINDS', 'Alike', 'Amplitude', 'AnyMode', 'Band', 'BandFit', 'Branch', 'Branch2', 'Candidate', 'Case', 'ChannelCut', 'ChannelFit', 'Checks', 'ComparedMode', 'ContactRatios', 'Coverage', 'CriticalSpeedSummary', 'Crossing', 'Crossing2', 'Crossing3', 'Curve', 'Curve2', 'CurveAtSpeed', 'DecadeGrid', 'Derivative', 'DiagramPole', 'Diameters', 'EffortAtPole', 'EffortResult', 'Evaluated', 'ExampleRecord', 'Excitation', 'ExcitationLine', 'FaultFrequency', 'FittedParameter', 'FixedFrameActuators', 'FixedFrameForce', 'FixedSweep', 'Frf', 'GainsResult', 'GainsResult2', 'GrowingPole', 'Harmonic', 'History', 'IdentifiedMode', 'IndicatorPca', 'IndicatorValue', 'Influence', 'InputResult', 'Kurtogram', 'Leads', 'Line', 'MacPair', 'Margin', 'Marker', 'MaxDifference', 'MeanMode', 'MemberSpeed', 'MemberSpeeds', 'MeshForce', 'MeshHistory', 'MeshPeak', 'MeshPhase', 'MeshResult', 'ModeResult', 'ModeResult2', 'ModeSummary', 'ModelComparison', 'ModelMode', 'MovedPole', 'NearMode', 'NoiseResult', 'ObservedResult', 'Onset', 'OperatingPoint', 'OrderCut', 'OrderMap', 'OtherSolution', 'OverCase', 'OverPath', 'Overlaid', 'Parameter', 'PcaScore', 'Peak', 'PhasingCheck', 'PhasingRule', 'Point', 'PointResult', 'Powers', 'Psd', 'PsdChannel', 'Radii', 'Range', 'Ratios', 'RecordInfo', 'RecordingPsd', 'RecordingResult', 'Region', 'Residual', 'Resonance', 'Resonance2', 'Response', 'RotatingFrequency', 'Row', 'SensorResult', 'ShapeEntry', 'ShownUnits', 'Sideband', 'Sidebands', 'Speed', 'SpeedMap', 'SpeedRow', 'Split', 'StabilityUsed', 'StageMesh', 'SteadyMeshForce', 'SteadyState', 'Subset', 'SweepPoint', 'TachoResult', 'TeResult', 'TeethResult', 'Threshold', 'Thresholds', 'TimeDomain', 'Torques', 'TrackedMode', 'TrainMode', 'TrainSpeeds', 'UnstablePole', 'WelchResult', 'Window', 'WithinMargin', 'ModalResult', 'FrameComparisonResult', 'SensitivityResult', 'CampbellResult', 'DampingVsSpeedResult', 'PoleMapResult', 'FrfResult', 'ForcedResponseResult', 'KinematicsResult', 'ParametricStabilityResult', 'MeshForcesResult', 'PolePlacementResult', 'ActuatorComparisonResult', 'SpectraResult', 'PcaResult', 'FrfEstimateResult', 'RunUpResult', 'ConditionMonitoringResult', 'ModalParametersResult', 'BearingStiffnessResult', 'ModalIdentificationResult', 'MacResult', 'FitResult', 'ValidationResult', 'StudyResult', 'TrainModalResult', 'TrainCampbellResult', 'TrainKinematicsResult', 'TrainForcedResponseResult']
