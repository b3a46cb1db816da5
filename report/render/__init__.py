"""Step 3 of the report: markdown and PNG plots from computed figures and the programs' own settings, one module per
group of sections. The prose states a setting only by reading it from what the program wrote (load.settings)."""
import matplotlib

matplotlib.use("Agg")  # before any module imports pyplot: the report runs without a display

from .arm import arm_comparison  # noqa: E402
from .formation import animation, formation, formation_obstacles  # noqa: E402
from .optimisers import (obstacle_comparison, open_space_comparison, scaling, spaces_comparison,  # noqa: E402
                         user_checker_comparison)
from .paper import paper  # noqa: E402
from .planners import headline, path_picture, planners, spatial_path_picture  # noqa: E402
from .reliability import deadlines, fuzz, stress, throughput  # noqa: E402
from .terrain import terrain_distance, terrain_optimisers, terrain_planners, terrain_trips  # noqa: E402
