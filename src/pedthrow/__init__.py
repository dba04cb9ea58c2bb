"""pedthrow: impulse-momentum vehicle-pedestrian impact and the enhanced Han-Brach throw model.

An open reproduction of R. M. Brach, "Impulse-Momentum Analysis of Multibody
Vehicle-Pedestrian Collision Simulations", EVU 2016.

Modules
-------
impact     point-mass impact (Eqs 1-7), energy loss, critical impulse ratio
throw      the enhanced Han-Brach throw model (every row of Appendix A/B)
formulas   Type I formulas (Toor-Araszewski, Eq 8)
data       presets and published values from data/
sheet      the Appendix sheet layout
"""

__version__ = "0.1.0"

from .impact import ImpactResult, impact
from .throw import ThrowResult, throw

__all__ = ["ImpactResult", "ThrowResult", "__version__", "impact", "throw"]
