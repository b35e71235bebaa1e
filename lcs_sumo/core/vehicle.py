"""One description of the ego car's size, read by every part that needs it.

The world session gives SUMO the ego's box, the motion model integrates with its wheelbase,
the BEV draws it, the expert and the monitors test it against other boxes: all from one
:class:`VehicleSpec` (as nuPlan's ``VehicleParameters``). The harness's reference point is
the rear-axle centre; SUMO's ``moveToXY`` places the front-bumper centre.
"""

from __future__ import annotations

from dataclasses import dataclass

from lcs_sumo.core.errors import ConfigValueError, require_positive


@dataclass(frozen=True)
class VehicleSpec:
    """A car's box and axle: length_m, width_m [m]; wheelbase_m [m] rear to front axle;
    front_overhang_m [m] front axle to front bumper. The rear overhang is what is left."""

    length_m: float = 4.6
    width_m: float = 1.9
    wheelbase_m: float = 2.7
    front_overhang_m: float = 0.95

    def __post_init__(self) -> None:
        require_positive(self, ("length_m", "width_m", "wheelbase_m", "front_overhang_m"))
        if self.wheelbase_m + self.front_overhang_m >= self.length_m:
            raise ConfigValueError(
                f"expected wheelbase + front overhang < length, got {self.wheelbase_m} + "
                f"{self.front_overhang_m} >= {self.length_m}")

    @property
    def rear_to_front_m(self) -> float:
        """Rear axle -> front bumper [m] along the heading (what ``moveToXY`` needs)."""
        return self.wheelbase_m + self.front_overhang_m

    @property
    def rear_overhang_m(self) -> float:
        """Rear bumper -> rear axle [m]."""
        return self.length_m - self.rear_to_front_m

    @property
    def rear_to_centre_m(self) -> float:
        """Rear axle -> box centre [m] along the heading."""
        return self.rear_to_front_m - 0.5 * self.length_m


#: The harness's ego: a mid-size passenger car.
EGO_VEHICLE = VehicleSpec()
