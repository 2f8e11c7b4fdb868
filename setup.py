"""Compile the committed generated C (``generated/``) into a shared library inside ``glider/``.

The library is plain C called through ctypes (no Python C-API), so it is built as an extension
whose only Python-facing content is the manifest it embeds. The build refuses generated C whose
hashes do not match ``generated/manifest.json`` (hand edits), and compiles with warnings as errors.
The embedded export's sources (``generated/export``, checked against their own manifest, whose
hash the main manifest records) go into the package as ``glider/_export`` (an editable install
reads them from the checkout instead).
"""

import hashlib
import json
import shutil
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).parent
BEGIN, END = "GLIDER-MANIFEST-BEGIN\n", "\nGLIDER-MANIFEST-END"
"""Markers around the embedded manifest: the runtime reads it from the library file's bytes
without loading the library (glider/_manifest.py)."""
GENERATED = ROOT / "generated"
CFLAGS = ["-O3", "-ffp-contract=off", "-fno-semantic-interposition", "-fno-math-errno",
          "-fno-trapping-math", "-fno-plt", "-Wall", "-Wextra", "-Wno-unused-parameter", "-Werror",
          "-std=c99"]
# CasADi's calling convention passes work arrays and a memory index that simple functions ignore,
# hence -Wno-unused-parameter; every other warning is an error. No contraction into fused
# multiply-adds (-ffp-contract=off, also -std=c99's default), and the four code-generation flags
# after it change no result (no reassociation, no finite-math assumption): CasADi's helpers
# (casadi_sq, casadi_fabs, casadi_fmin, ...) are global functions, which a shared library would
# otherwise call through the PLT and never inline (-fno-semantic-interposition); errno is never
# read, so sqrt needs no library fallback (-fno-math-errno); no FP trap is enabled, so selects may be
# computed branch-free (-fno-trapping-math); libm is called through the GOT directly (-fno-plt).
# Together they take a 300 s observer run in the field from about 28 to about 24 ms (README, Speed).


def _manifest() -> tuple[str, dict]:
    text = (GENERATED / "manifest.json").read_text(encoding="ascii")
    return text, json.loads(text)


def _checked_export(manifest: dict) -> Path:
    """``generated/export``, refused unless its manifest and every file match their hashes."""
    entry = manifest["export"]
    path = GENERATED / entry["manifest"]
    text = path.read_bytes()
    if hashlib.sha256(text).hexdigest() != entry["sha256"]:
        raise RuntimeError(f"{path} does not match generated/manifest.json: run `make generate`")
    for name, digest in json.loads(text)["files"].items():
        if hashlib.sha256((path.parent / name).read_bytes()).hexdigest() != digest:
            raise RuntimeError(f"generated/export/{name} does not match its manifest (edited by "
                               "hand?): run `make generate`")
    return path.parent


class BuildGenerated(build_ext):
    """Checks the generated C against its manifest and embeds the manifest in the library."""

    def build_extension(self, ext):
        text, manifest = _manifest()
        for name, digest in manifest["files"].items():
            actual = hashlib.sha256((GENERATED / name).read_bytes()).hexdigest()
            if actual != digest:
                raise RuntimeError(f"generated/{name} does not match generated/manifest.json "
                                   "(edited by hand?): run `make generate`")
        export = _checked_export(manifest)
        if not self.inplace:
            target = Path(self.build_lib) / "glider" / "_export"
            if target.exists():
                shutil.rmtree(target)
            shutil.copytree(export, target)
        blob = Path(self.build_temp) / "glider_manifest_blob.c"
        blob.parent.mkdir(parents=True, exist_ok=True)
        blob.write_text(
            "/* Written by setup.py: the manifest this library was compiled from, between markers. */\n"
            f"static const char text[] = {json.dumps(BEGIN + text + END)};\n"
            f"const char* glider_manifest(void) {{ return text + {len(BEGIN)}; }}\n",
            encoding="ascii",
        )
        ext.sources = [f"generated/{name}" for name in manifest["files"] if name.endswith(".c")]
        ext.sources.append(str(blob))
        super().build_extension(ext)

    def get_export_symbols(self, ext):
        return []


setup(
    ext_modules=[Extension("glider._libglider", sources=["generated/manifest.json"],
                           extra_compile_args=CFLAGS, libraries=["m"])],
    cmdclass={"build_ext": BuildGenerated},
)
