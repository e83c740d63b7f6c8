"""The file formats of training data, one module each, and reading a source whatever its format.

- :mod:`learning.formats.uci` — the UCI robot-failure files (traces)
- :mod:`learning.formats.paper` — the paper's ``attribute = value`` example format (feature vectors)
- :mod:`learning.formats.detect` — :func:`load_dataset`: a file, pipe or example store, told apart by content
- :mod:`learning.formats.text` — what the formats share (decoding, numbers, whole-or-nothing writes)
"""
from learning.formats.detect import FORMATS, detect_format, load_dataset, read_source
from learning.formats.paper import read_paper, write_paper
from learning.formats.text import write_text
from learning.formats.uci import read_uci, write_uci

__all__ = ["FORMATS", "detect_format", "load_dataset", "read_paper", "read_source", "read_uci", "write_paper",
           "write_text", "write_uci"]
