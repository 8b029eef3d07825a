"""Running `coif build` from Blender: finding the binary, the command line and its progress.
No bpy here, so the operator's modal loop and the tests share it.

When its stderr is not a terminal, coif prints one line as each pipeline stage ends
("coif: field done in 1.23 s", src/core/progress.cpp); the stages run in this order.
"""

import os
import queue
import re
import shutil
import subprocess
import threading

STAGES = ["head", "imaging", "sketch", "surfaces", "volume", "field", "growth", "styling", "export"]
_DONE_RE = re.compile(r"^coif: (\w+) done in ([0-9.]+) s")


class BuildError(Exception):
    pass


def find_coif(setting):
    """The coif executable from the add-on's preference: a path, or a name looked up in PATH."""
    name = (setting or "coif").strip()
    expanded = os.path.expanduser(name)
    if os.sep in expanded:
        if not os.path.isfile(expanded):
            raise BuildError(f"the coif binary {expanded} does not exist: set its path in "
                             "Edit > Preferences > Add-ons > Coif hair")
        if not os.access(expanded, os.X_OK):
            raise BuildError(f"{expanded} is not executable: set the coif binary's path in the "
                             "add-on's preferences")
        return os.path.abspath(expanded)
    found = shutil.which(expanded)
    if not found:
        raise BuildError(f"'{expanded}' is not in PATH: set the coif binary's path in "
                         "Edit > Preferences > Add-ons > Coif hair")
    return found


def default_output(project):
    """Where a build from Blender writes: beside the project, named so it never overwrites a
    file the artist exported by hand (NAME.blender.hair, its sidecar and head)."""
    base = os.path.splitext(os.path.abspath(project))[0]
    return base + ".blender.hair"


def build_command(coif, project, out, strands=0):
    cmd = [coif, "build", os.path.abspath(project), "--out", out]
    if strands > 0:
        cmd += ["--strands", str(int(strands))]
    return cmd


class BuildProcess:
    """coif build in the background; poll() returns (fraction, last stage) without blocking."""

    def __init__(self, cmd):
        self.cmd = cmd
        self.lines = []
        self._queue = queue.Queue()
        self.fraction, self.stage = 0.0, "starting"
        env = dict(os.environ)
        env.setdefault("OMP_WAIT_POLICY", "passive")
        try:
            self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                         stdin=subprocess.DEVNULL, env=env, text=True,
                                         errors="replace")
        except OSError as e:
            raise BuildError(f"cannot run {cmd[0]}: {e.strerror}") from None
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self):
        for line in self.proc.stdout:
            self._queue.put(line.rstrip("\n"))
        self.proc.stdout.close()
        self._queue.put(None)

    def poll(self):
        while True:
            try:
                line = self._queue.get_nowait()
            except queue.Empty:
                break
            if line is None:
                continue
            self.lines.append(line)
            m = _DONE_RE.match(line)
            if m and m.group(1) in STAGES:
                self.stage = m.group(1)
                self.fraction = (STAGES.index(self.stage) + 1) / len(STAGES)
        return self.fraction, self.stage

    def finished(self):
        return self.proc.poll() is not None and not self._reader.is_alive()

    def wait(self, on_progress=None):
        while not self.finished():
            self._reader.join(0.1)
            fraction, stage = self.poll()
            if on_progress:
                on_progress(fraction, stage)
        self.proc.wait()
        self.poll()
        return self.proc.returncode

    def cancel(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(5)
            except subprocess.TimeoutExpired:
                self.proc.kill()

    def error_message(self):
        """coif's own message (it names the file, the field and the fix), else the exit status."""
        errors = [ln for ln in self.lines if ln.startswith("coif: error") or "error:" in ln]
        text = errors[-1] if errors else (self.lines[-1] if self.lines else "")
        return f"coif build failed (exit status {self.proc.returncode}): {text}".rstrip(": ")
