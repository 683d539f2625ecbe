"""The runs behind docs/reproduction/REPORT.md: the paper's section 6 studies (cases 1, 2, 3 of
docs/cases.md) and the resolution study, each with the resolution it is run at and why.

A run is a case file plus --set overrides; `end_time` stops a run early where the study needs only part
of the fill (the run stops by itself at the case's fill threshold otherwise).
"""
from dataclasses import dataclass, field

PAPER_SPACING = 1e-3  # m, the paper's particle spacing


@dataclass(frozen=True)
class Study:
    name: str                 # also the run directory's name
    case: str                 # case file, relative to the repository root
    sets: tuple = ()          # --set KEY=VALUE overrides
    purpose: str = ""         # one line for the report
    spacing: float = PAPER_SPACING
    tags: tuple = field(default=())

    def all_sets(self):
        sets = list(self.sets)
        if self.spacing != PAPER_SPACING:
            sets.append(f"sph.spacing={self.spacing!r}")
        return sets


CASE1 = "examples/paper/case1_single_gate.toml"
CASE2_ONE = "examples/paper/case2_comb_one_gate.toml"
CASE2_THREE = "examples/paper/case2_comb_three_gates.toml"
CASE3 = "examples/paper/case3_capillary.toml"

# The comb mold at the paper's 1 mm needs about 1.4e10 particle-steps with one gate (over an hour and
# a half on this machine); 2 mm keeps 5 particles across each 1 cm branch and 6 across a cavity.
COMB_SPACING = 2e-3
# Case 3 compares gate pressures in time average "once the front is established": until resin first
# reaches a vent (about 0.7 s at 0.1 m/s) the mold is a spreading front, after it the outflow dominates.
CAPILLARY_END = 0.7

STUDIES = [
    Study("case1_u005", CASE1, ("simulation.end_time=8",),
          "case 1 at 0.05 m/s, full fill (Figs. 4-6)", tags=("case1", "velocity")),
    Study("case1_u01", CASE1, ("gate.gate.velocity=0.1", "simulation.end_time=4", "output.snapshot_interval=0.1"),
          "case 1 at 0.1 m/s, full fill (Fig. 7) and the capillary study's reference", tags=("case1", "velocity")),
    # 0.005 m/s fills in some 40 s of simulated time (8e9 particle-steps): run until the front's centre
    # is past the depth that Fig. 7 compares (about 40 % filled).
    Study("case1_u0005", CASE1, ("gate.gate.velocity=0.005", "simulation.end_time=10",
                                 "simulation.output_interval=0.1", "output.snapshot_interval=1.0"),
          "case 1 at 0.005 m/s to 10 s, for the front shape (Fig. 7)", tags=("case1", "velocity")),
    Study("case1_u005_fine", CASE1, ("simulation.end_time=1.0",),
          "case 1 at 0.05 m/s with twice the particles, to 1 s (resolution study)",
          spacing=PAPER_SPACING / 2 ** 0.5, tags=("resolution",)),
    # Filled to 99.9 %: at 99 % the bottom rows of the outer branches, next to their vents, are still dry.
    Study("case2_one_gate", CASE2_ONE, ("simulation.fill_threshold=0.999", "simulation.end_time=14"),
          "comb mold, one gate (Figs. 8-10)", spacing=COMB_SPACING, tags=("case2",)),
    Study("case2_three_gates", CASE2_THREE, ("simulation.fill_threshold=0.999", "simulation.end_time=6"),
          "comb mold, three gates (Figs. 8-10)", spacing=COMB_SPACING, tags=("case2",)),
    Study("case3_pc_off", CASE3, ('capillary.pressure="off"', f"simulation.end_time={CAPILLARY_END}"),
          "case 1 at 0.1 m/s without capillary pressure (Fig. 11 reference)", tags=("case3",)),
    Study("case3_pc_auto", CASE3, (f"simulation.end_time={CAPILLARY_END}",),
          "p_c from eqs. 3-4 (Fig. 11)", tags=("case3",)),
    Study("case3_pc_0.1MPa", CASE3, ("capillary.pressure=-1e5", f"simulation.end_time={CAPILLARY_END}"),
          "p_c = -0.1 MPa (Fig. 11)", tags=("case3",)),
    Study("case3_pc_1MPa", CASE3, ("capillary.pressure=-1e6", f"simulation.end_time={CAPILLARY_END}"),
          "p_c = -1 MPa (Fig. 11)", tags=("case3",)),
    Study("case3_pc_10MPa", CASE3, ("capillary.pressure=-1e7", f"simulation.end_time={CAPILLARY_END}"),
          "p_c = -10 MPa (Fig. 11)", tags=("case3",)),
    # The paper's literal CSF form at -0.1 MPa: the resin is in tension; shows why the datum is needed.
    Study("case3_csf_0.1MPa", CASE3, ("capillary.pressure=-1e5", 'capillary.method="csf"',
                                      f"simulation.end_time={CAPILLARY_END}"),
          "p_c = -0.1 MPa with the literal CSF force (tensile instability demonstration)", tags=("case3", "csf")),
]


def by_name(name):
    for s in STUDIES:
        if s.name == name:
            return s
    raise KeyError(name)
