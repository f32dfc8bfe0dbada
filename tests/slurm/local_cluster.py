"""A throw-away one-node Slurm cluster on localhost, for tests/slurm/slurm_sweep_test.py.

Everything lives in one temporary folder: the munge key, munged's socket, slurm.conf, the
controller's state, the node's spool, pid files and logs. The daemons listen on ports
picked free at start and munged on its own socket, so a system munge or Slurm (if one runs)
is neither used nor disturbed. Every process started here is found again by its SLURM_CONF
(in /proc/PID/environ) and ended at stop; a reaper outside the test's process tree does the
same if the test itself is killed, so no daemon or job outlives it.

Debian 12's slurm-wlm 22.05 and munge; root, because slurmd starts jobs as their users.
"""

import os
import pathlib
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

DAEMONS = ("munged", "slurmctld", "slurmd")
CLIENTS = ("sbatch", "scontrol", "squeue", "scancel", "sinfo")


class ClusterError(Exception):
    """A daemon did not start or the node never became idle; the message holds its log."""


def missing_programs():
    """The Slurm and munge programs this machine lacks (empty: all present)."""
    return [p for p in DAEMONS + CLIENTS if shutil.which(p) is None]


def free_ports(count):
    """COUNT distinct TCP ports free on localhost now (held open together while chosen)."""
    sockets = [socket.socket() for _ in range(count)]
    try:
        for s in sockets:
            s.bind(("127.0.0.1", 0))
        return [s.getsockname()[1] for s in sockets]
    finally:
        for s in sockets:
            s.close()


def processes_of(conf):
    """Pids of the processes that carry SLURM_CONF=CONF: our daemons, job steps and jobs."""
    marker = f"SLURM_CONF={conf}".encode()
    pids = []
    for entry in pathlib.Path("/proc").iterdir():
        if not entry.name.isdigit() or int(entry.name) == os.getpid():
            continue
        try:
            if marker in (entry / "environ").read_bytes().split(b"\0"):
                pids.append(int(entry.name))
        except OSError:  # gone, or a kernel thread
            continue
    return pids


def end_processes(pids, grace_s):
    """SIGTERM to PIDS, then SIGKILL to those still there after GRACE_S seconds."""
    for sig in (signal.SIGTERM, signal.SIGKILL):
        for pid in pids:
            try:
                os.kill(pid, sig)
            except ProcessLookupError:
                pass
        deadline = time.monotonic() + grace_s
        while time.monotonic() < deadline:
            pids = [p for p in pids if pathlib.Path(f"/proc/{p}").exists() and not _zombie(p)]
            if not pids:
                return
            time.sleep(0.1)


def _zombie(pid):
    try:
        return pathlib.Path(f"/proc/{pid}/stat").read_text().split(") ")[1].startswith("Z")
    except (OSError, IndexError):
        return True


def _reap_when_parent_dies(read_end, conf, root):
    """The reaper: detached from the test's process tree (so a test runner that kills the
    tree does not take it), it waits for the pipe to close, which happens however the test
    ends, then ends whatever still carries our SLURM_CONF and removes the folder."""
    if os.fork() > 0:
        os._exit(0)
    os.setsid()
    if os.fork() > 0:
        os._exit(0)
    devnull = os.open(os.devnull, os.O_RDWR)
    for fd in (0, 1, 2):
        os.dup2(devnull, fd)
    os.read(read_end, 1)  # returns at EOF: the test process is gone or stopped the cluster
    end_processes(processes_of(conf), grace_s=5.0)
    shutil.rmtree(root, ignore_errors=True)
    os._exit(0)


class LocalCluster:
    """`with LocalCluster() as cluster:` starts munged, slurmctld and slurmd and waits for
    the node to be idle; leaving the block cancels every job, stops them and removes the
    folder. `cluster.scratch` is a folder in it for the caller's files, removed with it
    however the caller ends."""

    def __init__(self, cpus=None, start_timeout_s=60.0):
        # The CPUs this process may use (nproc): never more than slurmd finds in the hardware.
        self.cpus = cpus or len(os.sched_getaffinity(0))
        self.start_timeout_s = start_timeout_s
        self.root = pathlib.Path(os.environ.get("TMPDIR", "/tmp")).resolve()
        self.node = socket.gethostname().split(".")[0]
        self.daemons = {}

    # ------------------------------------------------------------------------ set-up

    def __enter__(self):
        self.root = pathlib.Path(_make_root(self.root))
        self.conf = self.root / "slurm.conf"
        self.env = dict(os.environ, SLURM_CONF=str(self.conf))
        read_end, self._reaper_pipe = os.pipe()
        reaper = os.fork()
        if reaper == 0:
            os.close(self._reaper_pipe)
            _reap_when_parent_dies(read_end, str(self.conf), str(self.root))
        os.waitpid(reaper, 0)  # the first fork exits at once; its grandchild reaps
        os.close(read_end)
        try:
            self._write_files()
            self._start_munged()
            self._start("slurmctld", ["slurmctld", "-D", "-i"])
            self._start("slurmd", ["slurmd", "-D", "-N", self.node])
            self._wait_for_idle_node()
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def _write_files(self):
        for folder in ("state", "spool", "log", "scratch"):
            (self.root / folder).mkdir()
        self.scratch = self.root / "scratch"
        key = self.root / "munge.key"
        key.write_bytes(os.urandom(1024))
        key.chmod(0o600)
        self.conf.write_text(self.slurm_conf())

    def slurm_conf(self):
        r = self.root
        controller_port, node_port = free_ports(2)
        return "\n".join([
            "# A one-node test cluster written by tests/slurm/local_cluster.py.",
            "ClusterName=uavmarl-test",
            "SlurmctldHost=localhost",
            f"SlurmctldPort={controller_port}",
            f"SlurmdPort={node_port}",
            "SlurmUser=root",
            "SlurmdUser=root",
            "AuthType=auth/munge",
            "CredType=cred/munge",
            f"AuthInfo=socket={r}/munge.socket",
            f"StateSaveLocation={r}/state",
            f"SlurmdSpoolDir={r}/spool",
            f"SlurmctldPidFile={r}/slurmctld.pid",
            f"SlurmdPidFile={r}/slurmd.pid",
            f"SlurmctldLogFile={r}/log/slurmctld.log",
            f"SlurmdLogFile={r}/log/slurmd.log",
            "SlurmctldDebug=info",
            "SlurmdDebug=info",
            # No cgroups: containers rarely let a test mount or delegate them.
            "ProctrackType=proctrack/linuxproc",
            "TaskPlugin=task/none",
            "JobAcctGatherType=jobacct_gather/none",
            # No slurmdbd, so no sacct; every finished or requeued run is one line here.
            "AccountingStorageType=accounting_storage/none",
            "JobCompType=jobcomp/filetxt",
            f"JobCompLoc={r}/log/jobcomp.log",
            "SchedulerType=sched/builtin",
            "SelectType=select/cons_tres",
            "SelectTypeParameters=CR_Core",
            "MpiDefault=none",
            "JobRequeue=1",
            "ReturnToService=2",
            # The grace between SIGTERM and SIGKILL, as on most clusters.
            "KillWait=30",
            f"NodeName={self.node} NodeAddr=127.0.0.1 CPUs={self.cpus} State=UNKNOWN",
            "PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP",
            "",
        ])

    def _start_munged(self):
        # munged wants the socket's folder searchable by all, and the key its own.
        r = self.root
        self._start("munged", ["munged", "-F", f"--socket={r}/munge.socket",
                               f"--key-file={r}/munge.key", f"--log-file={r}/log/munged.log",
                               f"--pid-file={r}/munged.pid", f"--seed-file={r}/munged.seed"])
        self._wait(lambda: (r / "munge.socket").exists(), "munged", "its socket")

    def _start(self, name, command):
        log = open(self.root / "log" / f"{name}.stdout", "wb")
        self.daemons[name] = subprocess.Popen(command, env=self.env, stdout=log,
                                              stderr=subprocess.STDOUT, cwd=self.root)
        log.close()

    def _wait(self, ready, name, what):
        deadline = time.monotonic() + self.start_timeout_s
        while time.monotonic() < deadline:
            for daemon, process in self.daemons.items():
                if process.poll() is not None:
                    raise ClusterError(f"{daemon} exited with {process.returncode} while "
                                       f"waiting for {name}'s {what}:\n{self.logs(daemon)}")
            if ready():
                return
            time.sleep(0.2)
        raise ClusterError(f"{name}: no {what} after {self.start_timeout_s:.0f} s:\n"
                           + "\n".join(self.logs(d) for d in self.daemons))

    def _wait_for_idle_node(self):
        def idle():
            r = self.run(["sinfo", "-h", "-n", self.node, "-o", "%T"], check=False)
            return r.returncode == 0 and r.stdout.strip() == "idle"
        self._wait(idle, "slurmd", "idle node in sinfo")

    # ------------------------------------------------------------------------ use

    def run(self, command, check=True, **kwargs):
        """A Slurm client command against this cluster; its output as text."""
        result = subprocess.run(command, env=self.env, capture_output=True, text=True,
                                timeout=60, **kwargs)
        if check and result.returncode != 0:
            raise ClusterError(f"{' '.join(command)} exited {result.returncode}: "
                               f"{result.stderr.strip()}")
        return result

    def job(self, job_id):
        """`scontrol show job -o JOB_ID` as a dict (empty once the controller forgot it)."""
        r = self.run(["scontrol", "show", "job", "-o", str(job_id)], check=False)
        if r.returncode != 0 or not r.stdout.strip():
            return {}
        fields = {}
        for word in r.stdout.split():
            key, _, value = word.partition("=")
            fields.setdefault(key, value)
        return fields

    def completions(self):
        """The jobcomp/filetxt records: one dict per finished (or requeued) run."""
        path = self.root / "log" / "jobcomp.log"
        if not path.exists():
            return []
        return [dict(word.partition("=")[::2] for word in line.split())
                for line in path.read_text().splitlines() if line.strip()]

    def logs(self, daemon, lines=25):
        """The last LINES lines of DAEMON's log files, for a failure message."""
        text = []
        for path in sorted((self.root / "log").glob(f"{daemon}*")):
            tail = path.read_text(errors="replace").splitlines()[-lines:]
            text.append(f"--- {path.name} (last {len(tail)} lines)\n" + "\n".join(tail))
        return "\n".join(text) if text else f"--- no log of {daemon}"

    # ------------------------------------------------------------------------ tear-down

    def __exit__(self, *exc):
        if "slurmctld" in self.daemons and self.daemons["slurmctld"].poll() is None:
            self.run(["scancel", "--full", "--partition=test"], check=False)
            deadline = time.monotonic() + 15
            while time.monotonic() < deadline:
                squeue = self.run(["squeue", "-h", "-o", "%i"], check=False)
                if squeue.returncode != 0 or not squeue.stdout.strip():
                    break
                time.sleep(0.2)
        for name in reversed(list(self.daemons)):
            end_processes([self.daemons[name].pid], grace_s=10.0)
            self.daemons[name].wait()
        end_processes(processes_of(str(self.conf)), grace_s=5.0)
        os.close(self._reaper_pipe)  # the reaper checks once more and removes the folder
        return False


def _make_root(parent):
    root = tempfile.mkdtemp(prefix="uavmarl-slurm-", dir=parent)
    os.chmod(root, 0o755)  # munged refuses a socket folder others cannot search
    return root


if __name__ == "__main__":
    # By hand: python3 tests/slurm/local_cluster.py starts the cluster and prints sinfo.
    with LocalCluster() as cluster:
        print(cluster.run(["sinfo"]).stdout, end="")
    sys.exit(0)
