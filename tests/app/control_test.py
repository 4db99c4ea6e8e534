#!/usr/bin/env python3
"""control_test.py BODYNAV BOARD RIG OUT: the control socket of a running `bodynav run`.

Malformed, oversized and unknown requests each get one "error ..." line and the same connection
keeps being served; a valid sequence (status, mode, places, mark, goto) does what it says; the
socket has mode 0660; `bodynav ctl` speaks the protocol; a stale socket file is replaced; SIGTERM
removes the socket.
"""
import os, signal, socket, stat, subprocess, sys, time

bodynav, board, rig, out = sys.argv[1:5]
os.makedirs(out, exist_ok=True)
path = os.path.join(out, "control")
if os.path.exists(path):
    os.unlink(path)
# A stale socket left by a crashed run: bound, never listened on, closed.
stale = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
stale.bind(path)
stale.close()

cmd = bodynav.split()
proc = subprocess.Popen(cmd + ["run", "--board", board, "--rig", rig, "--control", path, "--quiet"],
                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
failures = []

def fail(why):
    proc.kill()
    o, e = proc.communicate()
    print(o, e)
    print("FAILED:", why)
    sys.exit(1)

def connect():
    s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    s.settimeout(120)  # frames are slow under qemu-user; the server answers between frames
    s.connect(path)
    return s

class Conn:
    def __init__(self):
        self.s, self.buf = connect(), b""
    def ask(self, raw):
        self.s.sendall(raw)
        while b"\n" not in self.buf:
            chunk = self.s.recv(4096)
            if not chunk:
                fail(f"connection closed after {raw[:60]!r}")
            self.buf += chunk
        line, self.buf = self.buf.split(b"\n", 1)
        return line.decode()

def expect(conn, raw, prefix):
    reply = conn.ask(raw)
    shown = raw if len(raw) < 70 else raw[:30] + b"..." + raw[-10:]
    print(f"{shown!r} -> {reply!r}")
    if not reply.startswith(prefix):
        fail(f"{shown!r}: expected a reply starting {prefix!r}, got {reply!r}")
    return reply

deadline = time.monotonic() + 300
while True:  # wait until the run listens (the stale file is replaced when it does)
    if proc.poll() is not None:
        fail(f"bodynav exited with {proc.returncode}")
    try:
        probe = connect()
        probe.close()
        break
    except (ConnectionRefusedError, FileNotFoundError):
        if time.monotonic() > deadline:
            fail("the control socket never accepted")
        time.sleep(0.2)

mode = stat.S_IMODE(os.stat(path).st_mode)
if mode != 0o660:
    fail(f"socket mode {oct(mode)}, not 0660")

c = Conn()
expect(c, b"help\n", "ok verbs: status, mode, mark NAME, goto PLACE, places, help")
# Bad requests: each answered with an error line, the connection stays usable.
expect(c, b"launch rockets\n", "error unknown verb 'launch'")
expect(c, b"\n", "error empty request")
expect(c, b"mark\n", "error mark takes 1 argument, got 0")
expect(c, b"status now\n", "error status takes 0 arguments, got 1")
expect(c, b"mark ../../etc/passwd\n", "error '../../etc/passwd' is not a place name")
expect(c, b"mark " + b"a" * 33 + b"\n", "error '" + "a" * 33 + "' is not a place name")
expect(c, b"mark caf\xc3\xa9\n", "error request holds a byte outside printable ASCII")
expect(c, b"mode\x00idle\n", "error request holds a byte outside printable ASCII")
expect(c, b"x" * 300 + b"\n", "error request longer than 256 bytes")
# Far over the limit and without a newline for a while: one error, then the tail is skipped.
expect(c, b"y" * 100000 + b"\nstatus\n", "error request longer than 256 bytes")
expect(c, b"", "ok mode ")
expect(c, b"goto nowhere\n", "error no place named 'nowhere'")

# A valid sequence. Recording starts at 0.5 s of the board's clock (scripted press).
while True:
    s = expect(c, b"status\n", "ok mode ")
    if " mode record " in s and " nodes 0 " not in s:
        break
    if time.monotonic() > deadline:
        fail("never recorded a node")
    time.sleep(0.5)
expect(c, b"mode\n", "ok record")
expect(c, b"places\n", "ok 0")
expect(c, b"mark kitchen\n", "ok marked kitchen at node ")
expect(c, b"mark kitchen\n", "error place 'kitchen' exists already")
expect(c, b"places\n", "ok 1 kitchen")
# Two clients at once; requests split across writes are put together.
d = Conn()
d.s.sendall(b"sta")
time.sleep(0.3)
expect(d, b"tus\r\n", "ok mode record")
expect(c, b"goto kitchen\n", "ok guiding to kitchen (node ")
expect(d, b"mode\n", "ok guide")

# The command-line client.
r = subprocess.run(cmd + ["ctl", "--socket", path, "places"], capture_output=True, text=True, timeout=300)
print("ctl places ->", r.returncode, r.stdout.strip(), r.stderr.strip())
if r.returncode != 0 or r.stdout.strip() != "ok 1 kitchen":
    fail("bodynav ctl places")
r = subprocess.run(cmd + ["ctl", "--socket", path, "goto", "attic"], capture_output=True, text=True, timeout=300)
print("ctl goto attic ->", r.returncode, r.stdout.strip())
if r.returncode != 1 or not r.stdout.startswith("error no place named 'attic'"):
    fail("bodynav ctl goto attic should print the error and exit 1")
r = subprocess.run(cmd + ["ctl", "--socket", path, "mark", "a/b"], capture_output=True, text=True, timeout=300)
print("ctl mark a/b ->", r.returncode, r.stderr.strip())
if r.returncode != 1 or "is not a place name" not in r.stderr:
    fail("bodynav ctl mark a/b should be refused locally")
c.s.close()
d.s.close()

# A second run cannot take over a live socket.
r = subprocess.run(cmd + ["run", "--board", board, "--control", path, "--seconds", "1"],
                   capture_output=True, text=True, timeout=300)
print("second run ->", r.returncode, r.stderr.strip())
if r.returncode == 0 or "another bodynav is listening there" not in r.stderr:
    fail("a second run on the same socket should fail clearly")

proc.send_signal(signal.SIGTERM)
o, e = proc.communicate(timeout=120)
print(o.strip())
if proc.returncode != 0:
    fail(f"exit {proc.returncode} after SIGTERM: {e}")
if os.path.exists(path):
    fail("the socket file is left behind after SIGTERM")
print("control socket ok")
