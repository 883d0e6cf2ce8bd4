"""The native FMU on every desktop platform, built here: the Windows and aarch64 Linux binaries run
the stored vectors under wine and qemu through a build of the C host for each, the macOS universal
file is checked as a Mach-O file (it cannot run here), and every binary exports the fmi2 functions
only and needs nothing beyond its platform's C runtime.
"""

import os
import re
import shutil
import struct
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import make_native_vectors as vectors
import numpy as np
import pytest
from fmpy import extract, read_model_description
from test_native import FMI2_FUNCTIONS, HOST_SOURCE, OUTPUTS, VECTORS

from combined_slip.fmi import interface

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "fmu_src" / "native"))
import platforms  # noqa: E402

AARCH64_SYSROOT = Path("/usr/aarch64-linux-gnu")
QEMU = "qemu-aarch64-static"
HOST_FLAGS = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-g0"]
# The Universal C Runtime's API sets and KERNEL32 are what every Windows 10 and later has.
WINDOWS_RUNTIME = re.compile(r"(api-ms-win-crt-[a-z]+-l1-1-0|KERNEL32)\.dll\Z")
# zig's Mach-O linker also exports the image-header symbols it defines; Apple's ld64 keeps them private.
MACHO_HEADER_SYMBOLS = {"__mh_dylib_header", "___dso_handle"}


# The Debian packages of the tools the platform checks run (.ci/run installs them when run as root).
APT_PACKAGES = {
    "llvm-nm": "llvm",
    "llvm-objdump": "llvm",
    "llvm-readelf": "llvm",
    "wine": "wine wine64",
    QEMU: "qemu-user-static",
}


def needs(*tools):
    missing = [tool for tool in tools if shutil.which(tool) is None]
    if missing:
        packages = " ".join(dict.fromkeys(APT_PACKAGES[tool] for tool in missing))
        pytest.skip(f"{', '.join(missing)} not installed: apt-get install {packages}")


def zig_or_skip():
    try:
        return platforms.zig_cc()
    except platforms.CrossCompilerMissing as missing:
        pytest.skip(str(missing))


# ---- The FMU for every platform ----


@pytest.fixture(scope="session")
def every_platform(tmp_path_factory):
    """The native FMU built by build_fmu.py with --platforms all, unpacked."""
    zig_or_skip()
    import build_fmu

    fmu = build_fmu.build_native(tmp_path_factory.mktemp("dist"), "all")
    root = Path(extract(str(fmu)))
    description = read_model_description(str(fmu))
    identifier = description.coSimulation.modelIdentifier
    yield SimpleNamespace(
        fmu=fmu,
        root=root,
        guid=description.guid,
        identifier=identifier,
        sources=root / "sources",
        resources=root / "resources",
        library={
            name: root / "binaries" / name / f"{identifier}{p.suffix}"
            for name, p in platforms.PLATFORMS.items()
        },
    )
    shutil.rmtree(root, ignore_errors=True)


def test_the_fmu_holds_a_binary_for_every_platform(every_platform):
    binaries = sorted(
        p.relative_to(every_platform.root).as_posix()
        for p in (every_platform.root / "binaries").rglob("*")
        if p.is_file()
    )
    assert binaries == sorted(
        p.relative_to(every_platform.root).as_posix() for p in every_platform.library.values()
    )


def test_the_default_build_is_the_host_alone(built_fmus):
    native_fmu = built_fmus["native"]
    listing = subprocess.run(
        [sys.executable, "-m", "zipfile", "-l", str(native_fmu)], capture_output=True, text=True
    )
    assert re.findall(r"binaries/[^/\s]+/", listing.stdout) == ["binaries/linux64/"]


def test_platform_lists_are_checked():
    assert platforms.select("all") == list(platforms.PLATFORMS.values())
    assert [p.name for p in platforms.select(" win64,darwin64,win64, ")] == ["win64", "darwin64"]
    for text in ("win32", "linux64,win32", ""):
        with pytest.raises(ValueError, match="choose from all, linux64"):
            platforms.select(text)


# ---- Exports and dependencies, read from each file format ----


def elf_dynamic(path):
    symbols = subprocess.run(
        ["llvm-nm", "-D", "--defined-only", str(path)], capture_output=True, text=True, check=True
    ).stdout
    exported = {line.split()[-1] for line in symbols.splitlines() if line.split()[1] in "TtDdBbRr"}
    dynamic = subprocess.run(
        ["llvm-readelf", "-d", str(path)], capture_output=True, text=True, check=True
    ).stdout
    needed = {line.split("[")[1].rstrip("]") for line in dynamic.splitlines() if "(NEEDED)" in line}
    return exported, needed


def test_the_aarch64_linux_library_exports_fmi2_only_and_needs_libc_and_libm(every_platform):
    needs("llvm-nm", "llvm-readelf")
    library = every_platform.library["aarch64-linux"]
    header = subprocess.run(["llvm-readelf", "-h", str(library)], capture_output=True, text=True).stdout
    assert "AArch64" in header and "DYN" in header
    exported, needed = elf_dynamic(library)
    assert exported == FMI2_FUNCTIONS
    assert needed == {"libc.so.6", "libm.so.6"}


def test_the_windows_dll_exports_fmi2_only_and_needs_the_c_runtime_only(every_platform):
    needs("llvm-objdump")
    headers = subprocess.run(
        ["llvm-objdump", "-p", str(every_platform.library["win64"])],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    assert "Machine: IMAGE_FILE_MACHINE_AMD64" in headers or "file format coff-x86-64" in headers
    table = headers.split("Export Table:")[1].split("\n\n")[0]
    exported = {m.group(1) for m in re.finditer(r"^\s+\d+\s+0x[0-9a-f]+\s+(\S+)$", table, re.MULTILINE)}
    assert exported == FMI2_FUNCTIONS
    imported = re.findall(r"DLL Name: (\S+)", headers)
    assert imported and all(WINDOWS_RUNTIME.match(name) for name in imported), imported


def test_the_macos_library_is_universal_with_the_same_exports_in_each_architecture(every_platform):
    needs("llvm-objdump", "llvm-nm")
    library = every_platform.library["darwin64"]
    slices = platforms.universal_slices(library.read_bytes())
    assert {cputype for cputype, _, _ in slices} == {platforms.CPU_TYPE_X86_64, platforms.CPU_TYPE_ARM64}
    for arch in ("x86_64", "arm64"):
        trie = subprocess.run(
            ["llvm-objdump", "--macho", "--exports-trie", f"--arch={arch}", str(library)],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        exported = set(re.findall(r"^0x[0-9A-F]+\s+(\S+)$", trie, re.MULTILINE))
        assert exported - MACHO_HEADER_SYMBOLS == {f"_{name}" for name in FMI2_FUNCTIONS}, arch
        commands = subprocess.run(
            ["llvm-objdump", "--macho", "--dylibs-used", f"--arch={arch}", str(library)],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        used = re.findall(r"^\s+(\S+) \(compatibility", commands, re.MULTILINE)
        assert used == [f"@rpath/{library.name}", "/usr/lib/libSystem.B.dylib"]  # its own id, then libSystem
        undefined = subprocess.run(
            ["llvm-nm", "-m", "--undefined-only", f"--arch={arch}", str(library)],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.splitlines()
        assert undefined and all(line.endswith("(from libSystem)") for line in undefined), arch


def thin_macho(cputype, size):
    return struct.pack("<III", platforms.MACHO_MAGIC_64, cputype, 3) + bytes(range(256)) * (size // 256)


def test_the_universal_header_places_each_slice_on_its_page():
    x86, arm = thin_macho(platforms.CPU_TYPE_X86_64, 5000), thin_macho(platforms.CPU_TYPE_ARM64, 70000)
    fat = platforms.universal_binary([x86, arm])
    assert fat[:8] == bytes.fromhex("cafebabe00000002")
    (_, _, x86_offset, x86_size, x86_align), (_, _, arm_offset, _, arm_align) = (
        struct.unpack_from(">IIIII", fat, 8 + 20 * k) for k in range(2)
    )
    assert (x86_offset, x86_size, x86_align) == (4096, len(x86), 12)
    assert arm_offset % 16384 == 0 and arm_offset >= x86_offset + x86_size and arm_align == 14
    assert platforms.universal_slices(fat) == [
        (platforms.CPU_TYPE_X86_64, 3, x86),
        (platforms.CPU_TYPE_ARM64, 3, arm),
    ]
    with pytest.raises(ValueError, match="thin 64-bit Mach-O"):
        platforms.universal_binary([b"\x7fELF" + bytes(12)])


# ---- Windows under wine, aarch64 Linux under qemu: the stored vectors ----


def vector_script(path):
    """The stored vectors as the C host's vectors mode reads them: each group's parameters and points."""
    kinds = {
        "Real": "real",
        "Integer": "integer",
        "Enumeration": "integer",
        "Boolean": "boolean",
        "String": "string",
    }
    lines, expected, points = [], [], []
    for group in VECTORS["groups"]:
        lines.append(f"group {group['name']}")
        for name, value in group["parameters"].items():
            variable = interface.BY_NAME[name]
            text = str(int(value)) if variable.kind in ("Boolean", "Integer", "Enumeration") else value
            lines.append(
                f"{kinds[variable.kind]} {interface.VALUE_REFERENCE[name]} "
                f"{repr(float(text)) if variable.kind == 'Real' else text}"
            )
        group_points = vectors.group_points(VECTORS, group)
        lines += [f"point {' '.join(repr(float(x)) for x in point)}" for point in group_points]
        expected.append(np.array(group["outputs"]))
        points += group_points
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return np.vstack(expected), points


def relative_difference(actual, expected):
    """The largest |actual - expected| / |expected| over the nonzero expected values."""
    nonzero = expected != 0.0
    return float(np.max(np.abs(actual - expected)[nonzero] / np.abs(expected[nonzero])))


def check_vectors(output, expected, points):
    actual = np.array([[float(x) for x in line.split()] for line in output.splitlines()])
    assert actual.shape == expected.shape
    excess = np.abs(actual - expected) - vectors.tolerance(expected, points)
    worst = np.unravel_index(np.argmax(excess), excess.shape)
    assert np.all(excess <= 0.0), (
        f"{OUTPUTS[worst[1]]} at (lambda, alpha, v, Fz) = {points[worst[0]]}: "
        f"{actual[worst]!r}, Python {expected[worst]!r}"
    )
    off_the_ground = np.array([point[3] <= 0.0 for point in points])
    assert np.all(actual[off_the_ground] == 0.0)  # zero forces off the ground, exactly
    return relative_difference(actual, expected)


def cross_host(every_platform, target, output):
    """The C host for a zig target, against the FMU's own sources."""
    command = [
        *zig_or_skip(),
        "-target",
        target,
        *HOST_FLAGS,
        "-I",
        str(every_platform.sources),
        "-o",
        str(output),
        str(HOST_SOURCE),
    ]
    if "linux" in target:
        command += ["-ldl", "-lm"]
    subprocess.run(command, check=True, capture_output=True, text=True, cwd=output.parent)
    return output


def windows_path(path):
    """wine's drive Z: is the Linux root."""
    return "Z:" + str(path).replace("/", "\\")


def test_the_windows_dll_reproduces_the_vectors_under_wine(every_platform, tmp_path):
    needs("wine")
    host = cross_host(every_platform, "x86_64-windows-gnu", tmp_path / "host.exe")
    expected, points = vector_script(tmp_path / "vectors.txt")
    environment = dict(
        os.environ, WINEPREFIX=str(tmp_path / "wine"), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml="
    )
    environment.pop("DISPLAY", None)
    done = subprocess.run(
        [
            "wine",
            str(host),
            "vectors",
            windows_path(every_platform.library["win64"]),
            every_platform.guid,
            "file:///" + windows_path(every_platform.resources).replace("\\", "/"),
            windows_path(tmp_path / "vectors.txt"),
        ],
        capture_output=True,
        text=True,
        env=environment,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-4000:]
    difference = check_vectors(done.stdout, expected, points)
    print(f"win64 under wine: largest relative difference {difference:.3g}")


def test_the_aarch64_library_reproduces_the_vectors_under_qemu(every_platform, tmp_path):
    needs(QEMU)
    if not (AARCH64_SYSROOT / "lib" / "libc.so.6").is_file():
        pytest.skip(f"no aarch64 glibc in {AARCH64_SYSROOT} (apt-get install libc6-arm64-cross)")
    host = cross_host(every_platform, f"aarch64-linux-gnu.{platforms.AARCH64_GLIBC}", tmp_path / "host")
    expected, points = vector_script(tmp_path / "vectors.txt")
    done = subprocess.run(
        [
            QEMU,
            "-L",
            str(AARCH64_SYSROOT),
            str(host),
            "vectors",
            str(every_platform.library["aarch64-linux"]),
            every_platform.guid,
            every_platform.resources.as_uri(),
            str(tmp_path / "vectors.txt"),
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-4000:]
    difference = check_vectors(done.stdout, expected, points)
    print(f"aarch64-linux under qemu: largest relative difference {difference:.3g}")


# ---- The same bits on every platform where model/vector_math.c replaces libm ----


def reads_a_tir_file(group):
    parameters = group["parameters"]
    return bool(parameters.get("tir_file")) or bool(parameters.get("tir_resource"))


def magic_formula_lines(output):
    """The output lines of the points of the groups whose curves are the Magic Formula, not a .tir file."""
    lines = iter(output.splitlines())
    kept = []
    for group in VECTORS["groups"]:
        group_lines = [next(lines) for _ in vectors.group_points(VECTORS, group)]
        if not reads_a_tir_file(group):
            kept += group_lines
    return kept


def linux64_vectors(every_platform, tmp_path):
    host = tmp_path / "host"
    subprocess.run(
        [
            "gcc",
            *HOST_FLAGS,
            "-I",
            str(every_platform.sources),
            "-o",
            str(host),
            str(HOST_SOURCE),
            "-ldl",
            "-lm",
        ],
        check=True,
    )
    done = subprocess.run(
        [
            str(host),
            "vectors",
            str(every_platform.library["linux64"]),
            every_platform.guid,
            every_platform.resources.as_uri(),
            str(tmp_path / "vectors.txt"),
        ],
        capture_output=True,
        text=True,
        check=True,
        timeout=600,
    )
    return done.stdout


def test_the_magic_formula_vectors_have_the_same_bits_on_win64_aarch64_and_linux64(every_platform, tmp_path):
    """The Magic Formula's atan and sin, the slips' atan2 and tan are the project's own kernels, so that the
    platforms' C runtimes (the UCRT's libm differs from glibc's by up to 1.4e-12) no longer enter these
    groups; a .tir file's curves still take libm's functions."""
    needs("wine", QEMU)
    if not (AARCH64_SYSROOT / "lib" / "libc.so.6").is_file():
        pytest.skip(f"no aarch64 glibc in {AARCH64_SYSROOT} (apt-get install libc6-arm64-cross)")
    vector_script(tmp_path / "vectors.txt")
    linux64 = magic_formula_lines(linux64_vectors(every_platform, tmp_path))
    windows_host = cross_host(every_platform, "x86_64-windows-gnu", tmp_path / "host.exe")
    environment = dict(
        os.environ, WINEPREFIX=str(tmp_path / "wine"), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml="
    )
    environment.pop("DISPLAY", None)
    win64 = subprocess.run(
        [
            "wine",
            str(windows_host),
            "vectors",
            windows_path(every_platform.library["win64"]),
            every_platform.guid,
            "file:///" + windows_path(every_platform.resources).replace("\\", "/"),
            windows_path(tmp_path / "vectors.txt"),
        ],
        capture_output=True,
        text=True,
        env=environment,
        check=True,
        timeout=600,
    )
    aarch64_host = cross_host(
        every_platform, f"aarch64-linux-gnu.{platforms.AARCH64_GLIBC}", tmp_path / "arm"
    )
    aarch64 = subprocess.run(
        [
            QEMU,
            "-L",
            str(AARCH64_SYSROOT),
            str(aarch64_host),
            "vectors",
            str(every_platform.library["aarch64-linux"]),
            every_platform.guid,
            every_platform.resources.as_uri(),
            str(tmp_path / "vectors.txt"),
        ],
        capture_output=True,
        text=True,
        check=True,
        timeout=600,
    )
    assert len(linux64) > 0.8 * sum(len(vectors.group_points(VECTORS, g)) for g in VECTORS["groups"])
    assert magic_formula_lines(win64.stdout) == linux64
    assert magic_formula_lines(aarch64.stdout) == linux64
