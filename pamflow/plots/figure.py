"""Writing a finished figure: one place for its layout, its folder and closing it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def save_figure(fig: Figure, path: str | Path, *, dpi: float | None = None,
                tight: bool = True, **savefig: Any) -> Path:
    """Lay the figure out (`tight_layout`, unless `tight` is False for axes placed by hand),
    create the folder, write the file and close the figure, whose memory a long job would
    otherwise keep. `dpi` None is matplotlib's default; `savefig` goes to `Figure.savefig`."""
    path = Path(path)
    if tight:
        fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi, **savefig)
    plt.close(fig)
    return path
