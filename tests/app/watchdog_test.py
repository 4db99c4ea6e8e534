#!/usr/bin/env python3
"""watchdog_test.py BODYNAV BOARD RIG OUT: `bodynav run` as systemd runs it (Type=notify).

Plays the service manager: a datagram socket as NOTIFY_SOCKET, WATCHDOG_USEC set, JOURNAL_STREAM
set. Checks READY=1 comes first, WATCHDOG=1 pings come while the loop runs, they stop once the
loop stalls (--stall-after-s), STATUS= lines, "<N>" priority prefixes on stderr, and that SIGTERM
still ends the stalled process cleanly (exit 0, STOPPING=1, motors off through the normal stop).
"""
import os, signal, socket, subprocess, sys, threading, time

bodynav, board, rig, out = sys.argv[1:5]
os.makedirs(out, exist_ok=True)
sock_path = os.path.join(out, "notify")
if os.path.exists(sock_path):
    os.unlink(sock_path)
sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
sock.bind(sock_path)
sock.settimeout(0.1)

WATCHDOG_S = 0.4  # pings due every 0.2 s
env = dict(os.environ, NOTIFY_SOCKET=sock_path, WATCHDOG_USEC=str(int(WATCHDOG_S * 1e6)),
           JOURNAL_STREAM="8:12345")
env.pop("WATCHDOG_PID", None)
stall_after_s = 30.0  # of the board's clock: 300 frames at 10 Hz, periodic STATUS= every 5 s.
# The simulated clock runs as fast as the CPU allows, and pings are timed in wall time (due every
# 0.2 s): 300 frames take long enough for several pings on any machine (~2 s here natively).
proc = subprocess.Popen(bodynav.split() + ["run", "--board", board, "--rig", rig,
                        "--stall-after-s", str(stall_after_s)],
                        env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
stderr_lines, stall_at = [], []

def read_stderr():
    for line in proc.stderr:
        stderr_lines.append(line.rstrip("\n"))
        if "frame loop stalled" in line:
            stall_at.append(time.monotonic())
threading.Thread(target=read_stderr, daemon=True).start()

messages = []  # (time, message)
def fail(why):
    proc.kill()
    print("\n".join(f"{t:8.3f} {m!r}" for t, m in messages))
    print("\n".join(stderr_lines))
    print("FAILED:", why)
    sys.exit(1)

t0 = time.monotonic()
deadline = t0 + 300  # generous: under qemu-user every frame is ~35x slower
quiet_after_stall_s = 3 * WATCHDOG_S
while time.monotonic() < deadline:
    if proc.poll() is not None:
        fail(f"bodynav exited early with {proc.returncode}")
    try:
        messages.append((time.monotonic() - t0, sock.recv(4096).decode()))
    except socket.timeout:
        pass
    if stall_at and time.monotonic() - stall_at[0] > quiet_after_stall_s:
        break
else:
    fail("the loop never stalled")

stall_t = stall_at[0] - t0
pings = [t for t, m in messages if "WATCHDOG=1" in m]
before = [t for t in pings if t <= stall_t]
after = [t for t in pings if t > stall_t + 0.2]  # one sent just before the stall may be in flight
if not messages or "READY=1" not in messages[0][1]:
    fail("the first notification is not READY=1")
if len(before) < 3:
    fail(f"only {len(before)} watchdog pings before the stall")
if after:
    fail(f"{len(after)} watchdog pings after the loop stalled at {stall_t:.2f} s")
if not any(m.startswith("STATUS=mode ") for _, m in messages):
    fail("no periodic STATUS= message")
gaps = [b - a for a, b in zip(before, before[1:])]

proc.send_signal(signal.SIGTERM)
try:
    stdout, _ = proc.communicate(timeout=60)
except subprocess.TimeoutExpired:
    fail("SIGTERM did not end the stalled process")
time.sleep(0.2)
while True:
    try:
        messages.append((time.monotonic() - t0, sock.recv(4096).decode()))
    except socket.timeout:
        break
if proc.returncode != 0:
    fail(f"exit {proc.returncode} after SIGTERM")
if not any("STOPPING=1" in m for _, m in messages):
    fail("no STOPPING=1")
if not stdout.startswith("run: "):
    fail(f"no run summary on stdout: {stdout!r}")
bad = [l for l in stderr_lines if not (l.startswith("<") and l[1] in "34567" and l[2:12] == ">bodynav: ")]
if bad:
    fail(f"stderr lines without a journal priority prefix: {bad}")
print(f"READY after {messages[0][0]:.2f} s; {len(before)} pings before the stall at {stall_t:.2f} s "
      f"(gaps {min(gaps):.2f}-{max(gaps):.2f} s), none in the {quiet_after_stall_s:.1f} s after; "
      f"SIGTERM: exit 0, STOPPING=1")
print(stdout.strip())
print("watchdog ok")
