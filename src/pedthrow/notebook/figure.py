"""A notebook shows the figure file it saved, not a new drawing of the figure.

:func:`pedthrow.present.plotting.save_figure` draws a figure twice, for its PNG (150 dpi) and
its PDF. The inline backend would draw it a third time, at the figure's own 100 dpi, for the
notebook. :func:`saved_figure` instead displays the PNG that was written, at the width the
inline backend would have given the figure: what the reader sees is the file in ``figures/``
(sharper on a high-density screen), and no figure is drawn only for the notebook.
"""

from __future__ import annotations

import io
from pathlib import Path

__all__ = ["saved_figure"]

_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def saved_figure(fig, png):
    """``png``, the file saved from ``fig``, as an image to display in ``fig``'s place;
    ``fig`` is closed, so the inline backend does not draw it again.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure ``png`` was saved from (its ``dpi`` sets the width shown).
    png : str or pathlib.Path
        The PNG :func:`pedthrow.present.plotting.save_figure` returned.

    Returns
    -------
    IPython.display.Image
        The file's bytes, shown ``width`` pixels wide: the file's width times ``fig.dpi``
        over the file's resolution, the size the inline backend shows ``fig`` at.
    """
    import matplotlib.pyplot as plt
    from IPython.display import Image
    from PIL import Image as PILImage

    path = Path(png)
    data = path.read_bytes()
    if data[:8] != _PNG_SIGNATURE:
        raise ValueError(f"png={str(path)!r} is not a PNG file")
    with PILImage.open(io.BytesIO(data)) as img:  # the bytes read once, for both
        width_px = img.width
        dpi = img.info.get("dpi", (fig.dpi,))[0]
    width = round(width_px * fig.dpi / dpi)
    plt.close(fig)
    return Image(data=data, width=width)  # IPython reads the format from the bytes
