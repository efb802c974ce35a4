#!/usr/bin/env python3
"""Bad inputs, as a careful user and a careless one give them, run through granclock.

Each case is a command line (and, where it needs one, a file made for it). Every case is
run once, with a wall-time limit, and classified by what the program did:

  clear     exit 1 or 2, one line on stderr that starts with "granclock:" and names
            what the case changed (the key, the flag or the file)
  accepted  exit 0 where the value may be valid (a case marked so)
  unclear   refused, but not in one clear line naming what was wrong
  silent    exit 0 where the input must be refused
  crash     killed by a signal, or an exit code other than 0, 1 and 2
  hang      still running at the limit

usage: bad_inputs.py GRANCLOCK SCENE SCRATCH [--list] [--jobs N]

SCENE is a small scene with frames (scenes/ci-small.toml); the cases that read a run
file read its run, made first in SCRATCH.

The test passes when no case is a crash, a hang or silent. It prints the counts by
class and every case that is not clear or accepted.
"""
import concurrent.futures
import os
import random
import shutil
import subprocess
import sys

LIMIT_SECONDS = 30

# Numeric scene keys, each with the values a careless user gives: signs, zeros,
# non-numbers, extremes and other types.
SCENE_NUMBERS = [
    "gravity", "container.compartment_width", "container.depth", "container.height",
    "container.hole_width", "container.hole_height", "container.hole_center_y",
    "container.hole_center_z", "small.radius", "large.radius", "small.mass", "large.mass",
    "small.count", "large.count", "collisions.particle_restitution",
    "collisions.wall_restitution", "collisions.contact_duration", "drive.vb",
    "initial.small_left_fraction", "initial.large_left_fraction", "initial.temperature",
    "initial.fill_height", "initial.seed", "output.duration", "output.count_interval",
    "output.energy_interval", "output.frame_interval", "output.checkpoint_interval",
    "engine.cell_size", "engine.rebase_interval", "limits.energy_growth",
    "limits.max_wall_hours",
]
# Values no key takes: every case must be refused.
REFUSED_VALUES = ["nan", "inf", "-inf", "1e999", "-1e300", "'\"text\"'", "true", "[1,2]",
                  "'{a=1}'", "''", "1,5"]
# Values some keys take (0x10 is TOML's 16): a case may pass, but must never crash or hang.
MAYBE_VALUES = ["-1", "0", "1e-300", "1e300", "1e6", "0.5", "0x10"]
# Valid values that ask for long work, not bad input: an output.duration of 1e6 is a run
# of a quarter of an hour.
LONG_WORK = {("output.duration", "1e6")}

DRIVES = {
    "saw-tooth": ["drive.vb", "drive.amplitude"],
    "triangle": ["drive.vb", "drive.amplitude"],
    "sinusoidal": ["drive.vb", "drive.amplitude", "drive.frequency"],
    "thermal": ["drive.temperature"],
}

# Flags with numbers, per command, and the command line they go on.
NUMERIC_FLAGS = [
    ("analyze {run}", "--transient"),
    ("analyze {run}", "--min-periods"),
    ("render {run} --still t=10 --out {out}.png", "--samples"),
    ("render {run} --strip 3 --out {out}.png", "--strip"),
    ("check-frame {run} --reference {out}.png", "--frame"),
    ("check-frame {run} --reference {out}.png --frame 1", "--tolerance"),
    ("check-frame {run} --reference {out}.png --frame 1", "--min-psnr"),
    ("plot {run} --counts {out}.png", "--from"),
    ("plot {run} --counts {out}.png", "--to"),
    ("model {scene}", "--D"),
    ("model {scene}", "--vb"),
    ("flux {run}", "--transient"),
    ("flux {run}", "--small-bin"),
    ("flux {run}", "--large-bin"),
    ("flux {run}", "--min-time"),
    ("assumptions {run}", "--transient"),
    ("assumptions {run}", "--small-bin"),
    ("assumptions {run}", "--batches"),
    ("assumptions {run}", "--min-samples"),
    ("assumptions {run}", "--min-time"),
    ("sweep {sweep}", "--jobs"),
    ("sweep {sweep}", "--point"),
    ("run {scene} --out {out}.h5", "--until"),
]
FLAG_VALUES = ["nan", "inf", "abc", "''", "1e999"]
MAYBE_FLAG_VALUES = ["-1", "-1e300", "0x1"]  # some flags take them (--from -1: from the start)

# Commands that read a file, with {file} where it goes.
FILE_READERS = [
    "run {file} --out {out}.h5", "analyze {file}", "render {file} --still t=1 --out {out}.png",
    "plot {file} --counts {out}.png", "export {file} --xyz {out}.xyz", "flux {file}",
    "assumptions {file}",
    "model {file}", "sweep {file}", "run --resume {file}",
    "check-frame {scene_run} --frame 0 --reference {file}",
]


def quote(text):
    return "'" + text.replace("'", "'\\''") + "'"


class Corpus:
    def __init__(self, granclock, scene, run_file, scratch):
        self.granclock, self.scene, self.run_file = granclock, scene, run_file
        self.scratch = scratch
        self.cases = []  # (name, shell command, may_pass, named word)
        self.counter = 0

    def out(self):
        self.counter += 1
        return os.path.join(self.scratch, "out", "case%04d" % self.counter)

    def add(self, name, args, named, may_pass=False):
        command = quote(self.granclock) + " " + args
        self.cases.append((name, command, may_pass, named))

    def file(self, name, data):
        path = os.path.join(self.scratch, "files", name)
        with open(path, "wb") as f:
            f.write(data)
        return path

    def scene_values(self):
        base = quote(self.scene) + " --quiet --set output.duration=20"
        for key in SCENE_NUMBERS:
            for value in REFUSED_VALUES:
                self.add("scene %s=%s" % (key, value),
                         "run %s --set %s=%s --out %s.h5" % (base, key, value, self.out()),
                         key)
            for value in MAYBE_VALUES:
                if (key, value) in LONG_WORK:
                    continue
                self.add("scene %s=%s" % (key, value),
                         "run %s --set %s=%s --out %s.h5" % (base, key, value, self.out()),
                         key, may_pass=True)
        for drive, keys in DRIVES.items():
            for key in keys:
                for value in REFUSED_VALUES + MAYBE_VALUES:
                    self.add("drive %s %s=%s" % (drive, key, value),
                             "run %s --set drive.kind=%s --set %s=%s --out %s.h5"
                             % (base, drive, key, value, self.out()), key,
                             may_pass=value in MAYBE_VALUES)
        for word in ["drive.kind=sawtooth", "drive.kind=''", "drive.kind=1", "name='../x'",
                     "name='a/b'", "name=''", "colours.by=mass", "camera.preset=top-down",
                     "movie.codec=mp3"]:
            key = word.split("=")[0]
            self.add("scene word %s" % word,
                     "run %s --set %s --out %s.h5" % (base, word, self.out()), key)

    def unknown_keys(self):
        base = quote(self.scene) + " --quiet --set output.duration=20"
        rng = random.Random(2026)
        for key in SCENE_NUMBERS + ["drive.amplitude", "drive.kind", "name"]:
            table, _, leaf = key.rpartition(".")
            for typo in {leaf[:-1], leaf + "s", leaf.upper(), leaf[1:]}:
                if not typo:
                    continue
                wrong = (table + "." if table else "") + typo
                self.add("unknown key %s" % wrong,
                         "run %s --set %s=1 --out %s.h5" % (base, wrong, self.out()), typo)
            junk = "".join(rng.choice("abcxyz") for _ in range(6))
            self.add("unknown table %s" % junk,
                     "run %s --set %s.%s=1 --out %s.h5" % (base, junk, key, self.out()), junk)

    def flags(self):
        sweep = os.path.join(os.path.dirname(self.scene), "ci-sweep.toml")
        for line, flag in NUMERIC_FLAGS:
            for value in FLAG_VALUES + MAYBE_FLAG_VALUES:
                args = line.format(run=quote(self.run_file), scene=quote(self.scene),
                                   sweep=quote(sweep), out=self.out())
                self.add("flag %s %s" % (flag, value), "%s %s %s" % (args, flag, value), flag,
                         may_pass=value in MAYBE_FLAG_VALUES)
        for word in ["rnu", "runn", "--frobnicate", "run --frobnicate", "analyze", "render",
                     "export", "-- run", "run --set", "run --set novalue", "plot"]:
            # A subcommand alone lacks its file: the message says it is required.
            bare = word in ("analyze", "render", "export", "plot")
            self.add("words %s" % word, word, "required" if bare else word.split()[-1].lstrip("-"))

    def files(self):
        folder = os.path.join(self.scratch, "files")
        fifo = os.path.join(folder, "a-fifo")
        os.mkfifo(fifo)
        good = open(self.run_file, "rb").read()
        made = {
            "missing": os.path.join(folder, "no-such-file"),
            "folder": folder,
            "dev-null": "/dev/null",
            "dev-zero": "/dev/zero",
            "fifo": fifo,
            "empty": self.file("empty.h5", b""),
            "garbage": self.file("garbage.h5", bytes(random.Random(1).randrange(256)
                                                     for _ in range(4096))),
            "text": self.file("text.h5", b"hello\n"),
            "truncated-run": self.file("truncated.h5", good[: len(good) // 3]),
            "half-header": self.file("half.h5", good[:600]),
            "toml-as-run": self.file("scene.h5", open(self.scene, "rb").read()),
            "run-as-toml": self.file("run.toml", good),
            "bad-toml": self.file("bad.toml", b"[small\nradius = \n"),
            "binary-toml": self.file("binary.toml", bytes(range(256))),
        }
        # Files that are what the command reads, whatever their names say: an empty scene
        # is every default, a run file named .toml is a run file.
        run_readers = [r for r in FILE_READERS if r.split()[0] in
                       ("analyze", "render", "plot", "export", "flux")] + ["run --resume {file}"]
        valid = {("empty", "run {file} --out {out}.h5"), ("empty", "model {file}"),
                 ("toml-as-run", "run {file} --out {out}.h5"), ("toml-as-run", "model {file}")}
        valid |= {("run-as-toml", reader) for reader in run_readers}
        for kind, path in made.items():
            for reader in FILE_READERS:
                args = reader.format(file=quote(path), out=self.out(),
                                     scene_run=quote(self.run_file))
                self.add("file %s: %s" % (kind, reader.split()[0]), args,
                         os.path.basename(path), may_pass=(kind, reader) in valid)

    def damaged_runs(self, count):
        good = bytearray(open(self.run_file, "rb").read())
        rng = random.Random(2026)
        readers = ["analyze {file}", "render {file} --still t=100 --out {out}.png",
                   "export {file} --xyz {out}.xyz", "flux {file}", "assumptions {file}",
                   "run --resume {file}"]
        for k in range(count):
            data = bytearray(good)
            byte = rng.randrange(len(data))
            data[byte] ^= 1 << rng.randrange(8)
            path = self.file("flipped%04d.h5" % k, bytes(data))
            reader = readers[k % len(readers)]
            # A flip may hit bytes nothing reads: then the command runs as on the good file.
            self.add("bit %d of byte %d: %s" % (k, byte, reader.split()[0]),
                     reader.format(file=quote(path), out=self.out()), "flipped", may_pass=True)


def classify(case):
    name, command, may_pass, named = case
    # exec: the shell becomes granclock, so that the limit kills the program itself.
    process = subprocess.Popen(["/bin/sh", "-c", "exec " + command], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
    try:
        _, stderr = process.communicate(timeout=LIMIT_SECONDS)
    except subprocess.TimeoutExpired:
        process.kill()
        process.communicate()
        return "hang", name, command, ""
    done = subprocess.CompletedProcess(command, process.returncode, b"", stderr)
    err = done.stderr.decode(errors="replace")
    code = done.returncode
    if code < 0 or code not in (0, 1, 2) or "terminate called" in err:
        return "crash", name, command, err
    if code == 0:
        return ("accepted" if may_pass else "silent"), name, command, err
    lines = [line for line in err.splitlines() if line.strip()]
    one_clear_line = len(lines) == 1 and lines[0].startswith("granclock")
    names_it = named.lower() in err.lower() or may_pass
    return ("clear" if one_clear_line and names_it else "unclear"), name, command, err


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    jobs = int(sys.argv[sys.argv.index("--jobs") + 1]) if "--jobs" in sys.argv else 2
    if "--jobs" in sys.argv:
        args.remove(str(jobs))
    granclock, scene, scratch = args[:3]
    shutil.rmtree(scratch, ignore_errors=True)
    for sub in ("out", "files"):
        os.makedirs(os.path.join(scratch, sub))
    run_file = os.path.join(scratch, "good-run.h5")
    subprocess.run([granclock, "run", scene, "--quiet", "--out", run_file], check=True,
                   stdout=subprocess.DEVNULL)
    corpus = Corpus(granclock, scene, run_file, scratch)
    corpus.scene_values()
    corpus.unknown_keys()
    corpus.flags()
    corpus.files()
    corpus.damaged_runs(200)
    if "--list" in sys.argv:
        for name, command, _, _ in corpus.cases:
            print(name, "\t", command)
        return 0
    counts = {}
    bad = []
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        for verdict, name, command, err in pool.map(classify, corpus.cases):
            counts[verdict] = counts.get(verdict, 0) + 1
            if verdict not in ("clear", "accepted"):
                bad.append((verdict, name, command, err))
    for verdict, name, command, err in sorted(bad):
        print("%-8s %s\n         %s\n         %s" % (verdict, name, command,
                                                   err.strip().replace("\n", "\n         ")))
    print("bad inputs: %d cases: %s" % (len(corpus.cases), ", ".join(
        "%s %d" % (v, counts.get(v, 0))
        for v in ("clear", "accepted", "unclear", "silent", "crash", "hang"))))
    shutil.rmtree(scratch, ignore_errors=True)
    return 1 if any(counts.get(v, 0) for v in ("silent", "crash", "hang")) else 0


if __name__ == "__main__":
    sys.exit(main())
