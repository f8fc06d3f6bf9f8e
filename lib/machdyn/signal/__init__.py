"""machdyn.signal — signal processing for condition monitoring (knows nothing of models).

Spectra and PSD (:mod:`._spectrum`), time-synchronous averaging (:mod:`._tsa`),
amplitude statistics (:mod:`._stats`), envelope analysis (:mod:`._envelope`); FRF,
filter functions, wavelets, impact localisation on a wavelet map (:mod:`._impacts`),
rotating-machine helpers and gear condition indicators (:mod:`._gear_indicators`: FM0, FM4,
M6A, M8A, NA4, NB4, SER), synthetic gear-train records of known line content
(:mod:`._gear_synthetic`) in the other private modules.
Public names are re-exported here.
"""
from ._spectrum import *  # noqa: F401,F403
from ._tsa import *  # noqa: F401,F403
from ._stats import *  # noqa: F401,F403
from ._envelope import *  # noqa: F401,F403
from ._frf import *  # noqa: F401,F403
from ._filter_function import *  # noqa: F401,F403
from ._wavelet import *  # noqa: F401,F403
from ._impacts import *  # noqa: F401,F403
from ._rotating import *  # noqa: F401,F403
from ._gear_indicators import *  # noqa: F401,F403
from ._gear_synthetic import *  # noqa: F401,F403
