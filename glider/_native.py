"""The compiled library of generated functions: located, checked and wrapped for zero-copy calls.

The library lives next to this file and is loaded by its absolute path (never through the working
directory or the loader's search paths). It embeds the manifest it was compiled from; when the
package sits in a source checkout whose ``generated/manifest.json`` differs, the library is stale
and is refused. Calls go through ctypes with fixed argument types on preallocated NumPy buffers.
"""

from __future__ import annotations

import ctypes
import importlib.machinery
import json
from functools import cached_property
from pathlib import Path

import numpy as np

PACKAGE_DIR = Path(__file__).resolve().parent
LIBRARY_STEM = "_libglider"
SOURCE_MANIFEST = PACKAGE_DIR.parent / "generated" / "manifest.json"


class StaleLibraryError(ImportError):
    """The compiled library does not match the generated code it should have been built from."""


def library_path(package_dir: Path = PACKAGE_DIR) -> Path:
    """Absolute path of the compiled library inside the package."""
    for suffix in importlib.machinery.EXTENSION_SUFFIXES:
        candidate = package_dir / f"{LIBRARY_STEM}{suffix}"
        if candidate.is_file():
            return candidate
    raise ImportError(
        f"the compiled glider library ({LIBRARY_STEM}*.so) is missing from {package_dir}: "
        "install the package with `pip install .` (or `pip install -e .`), which compiles generated/"
    )


def check_fresh(embedded: str, source_manifest: Path = SOURCE_MANIFEST) -> None:
    """Raise :class:`StaleLibraryError` if ``source_manifest`` exists and differs from ``embedded``.

    ``embedded`` is the manifest text compiled into the library; ``source_manifest`` is the one of
    the checkout the package was installed from (present for editable installs).
    """
    if not source_manifest.is_file():
        return
    current = source_manifest.read_text(encoding="ascii")
    if current != embedded:
        built = json.loads(embedded)["files"]
        now = json.loads(current)["files"]
        changed = sorted(k for k in set(built) | set(now) if built.get(k) != now.get(k))
        raise StaleLibraryError(
            f"the compiled library {LIBRARY_STEM} was built from older generated code than "
            f"{source_manifest} (changed: {', '.join(changed) or 'signatures'}); rebuild it with "
            "`pip install -e .` (or `make install`)"
        )


class Library:
    """The loaded shared library and the manifest it carries."""

    def __init__(self, path: Path, source_manifest: Path = SOURCE_MANIFEST) -> None:
        if not path.is_absolute():
            raise ValueError(f"library path must be absolute, got {path}")
        self.path = path
        self._cdll = ctypes.CDLL(str(path))
        getter = self._cdll.glider_manifest
        getter.restype = ctypes.c_char_p
        getter.argtypes = []
        self.manifest_text: str = getter().decode("ascii")
        check_fresh(self.manifest_text, source_manifest)
        self.manifest: dict = json.loads(self.manifest_text)

    def symbol(self, name: str):
        """The C entry point ``name`` with CasADi's calling convention."""
        fn = getattr(self._cdll, name)
        fn.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p,
                       ctypes.c_int]
        fn.restype = ctypes.c_int
        return fn

    def function(self, name: str) -> GeneratedFunction:
        """A new :class:`GeneratedFunction` (with its own buffers) for the generated ``name``."""
        try:
            signature = self.manifest["functions"][name]
        except KeyError:
            raise KeyError(f"no generated function {name!r} in {self.path.name}") from None
        return GeneratedFunction(name, signature, self.symbol(name))

    def vector_names(self, kind: str) -> tuple[str, ...]:
        """Names, in order, of a vector crossing the boundary (``state``, ``params``, ``gains``...)."""
        return tuple(self.manifest["vectors"][kind])


class GeneratedFunction:
    """One generated function bound to preallocated, column-major input and output buffers.

    ``inputs[name]`` and ``outputs[name]`` are NumPy arrays (1-D for vectors, 2-D Fortran-ordered
    for matrices) that the C code reads and writes in place; :meth:`call` runs the function on them
    without any conversion or allocation.
    """

    def __init__(self, name: str, signature: dict, entry) -> None:
        self.name = name
        self.signature = signature
        self.inputs = {a["name"]: self._buffer(a) for a in signature["inputs"]}
        self.outputs = {a["name"]: self._buffer(a) for a in signature["outputs"]}
        self._iw = np.zeros(max(signature["sz_iw"], 1), dtype=np.int64)
        self._w = np.zeros(max(signature["sz_w"], 1), dtype=np.float64)
        args = (ctypes.c_void_p * max(signature["sz_arg"], 1))(
            *[b.ctypes.data for b in self.inputs.values()])
        res = (ctypes.c_void_p * max(signature["sz_res"], 1))(
            *[b.ctypes.data for b in self.outputs.values()])
        self._keep = (args, res)
        self._entry = entry
        self._argv = (ctypes.addressof(args), ctypes.addressof(res), self._iw.ctypes.data,
                      self._w.ctypes.data, 0)

    @staticmethod
    def _buffer(arg: dict) -> np.ndarray:
        if arg["cols"] == 1:
            return np.zeros(arg["rows"], dtype=np.float64)
        return np.zeros((arg["rows"], arg["cols"]), dtype=np.float64, order="F")

    def call(self) -> None:
        """Evaluate on the current input buffers, writing the output buffers in place."""
        if self._entry(*self._argv):
            raise RuntimeError(f"generated function {self.name} reported an error")

    def __call__(self, **inputs: np.ndarray) -> dict[str, np.ndarray]:
        """Copy ``inputs`` into the buffers, evaluate, and return copies of every output."""
        for key, value in inputs.items():
            self.inputs[key][...] = value
        self.call()
        return {k: v.copy() for k, v in self.outputs.items()}

    @cached_property
    def n_instructions(self) -> int:
        """CasADi's instruction count of the function (from the manifest)."""
        return int(self.signature["n_instructions"])


_LIBRARY: Library | None = None


def library() -> Library:
    """The package's compiled library, loaded once."""
    global _LIBRARY
    if _LIBRARY is None:
        _LIBRARY = Library(library_path())
    return _LIBRARY


def vector_names(kind: str) -> tuple[str, ...]:
    """Names, in the generated code's order, of ``state``, ``params``, ``gains``, ``flags``,
    ``errors``, ``pid_gains``, ``obs_gains``, ``measurement`` ... (from the manifest)."""
    return library().vector_names(kind)
