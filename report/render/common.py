"""Shared by the sections: number formatting and saving a figure."""
import math
import os

import matplotlib.pyplot as plt


def fmt(value, spec=".4f"):
    """A number, or '–' for an infinite or missing one."""
    return format(value, spec) if value is not None and value < math.inf else "–"


def describe(values):
    return " / ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in values) if values else "unknown"


def fraction_of(value, symbol):
    """\value times \symbol: 0.02, 'Δ' → 'Δ/50' when the reciprocal is a whole number, else '0.3·Δ'."""
    inverse = 1.0 / value
    return f"{symbol}/{inverse:.0f}" if abs(inverse - round(inverse)) < 1e-9 else f"{value:g}·{symbol}"


def save(fig, results, name, dpi=110):
    fig.tight_layout()
    fig.savefig(os.path.join(results, name), dpi=dpi)
    plt.close(fig)


# The paper's experiments.
