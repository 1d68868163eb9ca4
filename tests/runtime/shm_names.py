"""The shared-memory segments (/dev/shm) of the alphred processes one test starts, for its check
that none is left behind.

A run's topics are named "alphred.<unit><pid>_<k>.<topic>" (src/ipc/shm_topic.cc,
process_link::NewSession: unit est, ctl, mpc, pln or tel; pid the alphred process the test
started). Only those count: ctest -j runs other process tests beside this one, whose live
segments are theirs; and pids are reused, so a name of the pid that was there before the launch
(left by an earlier process with that pid) is not this run's either.

    segments = OwnSegments()
    r = segments.run([alphred, "serve", ...], timeout=120)   # subprocess.run(capture_output=True, text=True)
    p = segments.popen([alphred, "run", ...], stdout=subprocess.PIPE)
    left = segments.left()          # every started run's names still in /dev/shm
    left = segments.left(p.pid)     # one run's"""
import os
import re
import subprocess

SHM_DIR = "/dev/shm"
_NAME = re.compile(r"alphred\.[a-z]+(\d+)_")


def _names_of(pid, names):
    return {n for n in names if (m := _NAME.match(n)) and int(m.group(1)) == pid}


class OwnSegments:
    def __init__(self):
        self._before = {}   # pid -> its names already in /dev/shm when it was launched

    def popen(self, cmd, **kwargs):
        """subprocess.Popen(cmd, **kwargs), the process's segments noted."""
        existing = set(os.listdir(SHM_DIR))
        p = subprocess.Popen(cmd, **kwargs)
        self._before[p.pid] = _names_of(p.pid, existing)
        return p

    def run(self, cmd, timeout=None):
        """subprocess.run(cmd, capture_output=True, text=True, timeout=timeout), the process's
        segments noted."""
        p = self.popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            stdout, stderr = p.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            p.kill()
            p.communicate()
            raise
        return subprocess.CompletedProcess(cmd, p.returncode, stdout, stderr)

    def left(self, pid=None):
        """The started runs' names still in /dev/shm (of the run of `pid` alone if given), sorted."""
        now = set(os.listdir(SHM_DIR))
        pids = self._before if pid is None else (pid,)
        return sorted(n for q in pids for n in _names_of(q, now) - self._before[q])
