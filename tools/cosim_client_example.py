#!/usr/bin/env python3
"""Drive `cargodyn serve` over the cosim protocol (docs/cosim-protocol.md), standard library only.

A stand-in for any multibody tool: connects, does the versioned handshake, sends a few exchange
intervals of a tank braking at constant deceleration from 20 m/s, prints the cargo wrench of
each, and shuts the session down.

    cargodyn serve scenarios/SOME.toml --port 50123 &
    /usr/bin/python3 tools/cosim_client_example.py --port 50123 --intervals 10 --trace
"""

import argparse
import socket
import struct
import sys
import zlib

MAGIC = 0x4E594443  # b"CDYN"
VERSION = 1
HELLO, WELCOME, ADVANCE, WRENCH = 1, 2, 3, 4
SHUTDOWN, GOODBYE, ERROR = 9, 10, 11
TYPE_NAMES = {1: "hello", 2: "welcome", 3: "advance", 4: "wrench", 5: "save_state", 6: "state",
              7: "restore_state", 8: "restored", 9: "shutdown", 10: "goodbye", 11: "error"}
MAX_PAYLOAD = 1 << 20  # this example never needs state frames, so it refuses anything larger


class ProtocolError(Exception):
    pass


def hexdump(direction, frame):
    """Print a frame 16 bytes a line, as in the annotated exchange of the protocol document."""
    kind = TYPE_NAMES.get(struct.unpack_from("<H", frame, 4)[0], "?")
    print(f"{direction} {kind} frame, {len(frame)} bytes")
    for offset in range(0, len(frame), 16):
        chunk = frame[offset:offset + 16]
        print(f"  {offset:04x}  {' '.join(f'{b:02x}' for b in chunk)}")


class Connection:
    def __init__(self, host, port, timeout, trace):
        self.sock = socket.create_connection((host, port), timeout=timeout)
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self.trace = trace

    def send(self, kind, payload=b""):
        header = struct.pack("<IHHI", MAGIC, kind, 0, len(payload))
        frame = header + payload
        frame += struct.pack("<I", zlib.crc32(frame))
        if self.trace:
            hexdump(">>", frame)
        self.sock.sendall(frame)

    def recv_exact(self, n):
        data = bytearray()
        while len(data) < n:
            chunk = self.sock.recv(n - len(data))  # raises socket.timeout when the server is silent
            if not chunk:
                raise ProtocolError(f"server closed the connection ({len(data)} of {n} bytes)")
            data += chunk
        return bytes(data)

    def recv(self):
        header = self.recv_exact(12)
        magic, kind, flags, length = struct.unpack("<IHHI", header)
        if magic != MAGIC:
            raise ProtocolError(f"bad magic 0x{magic:08X}, expected 0x{MAGIC:08X}")
        if flags != 0 or length > MAX_PAYLOAD:
            raise ProtocolError(f"bad frame: flags {flags}, length {length}")
        rest = self.recv_exact(length + 4)
        payload, (crc,) = rest[:length], struct.unpack("<I", rest[length:])
        if zlib.crc32(header + payload) != crc:
            raise ProtocolError("checksum mismatch: garbled frame")
        if self.trace:
            hexdump("<<", header + rest)
        if kind == ERROR:
            code, _ = struct.unpack_from("<HH", payload)
            raise ProtocolError(f"server error {code}: {payload[4:].decode(errors='replace')}")
        return kind, payload

    def expect(self, kind):
        got, payload = self.recv()
        if got != kind:
            raise ProtocolError(f"expected {TYPE_NAMES[kind]}, got {TYPE_NAMES.get(got, got)}")
        return payload


def tank_motion(t, v0, deceleration):
    """Tank frame pose and rates at time t: straight braking, no rotation (24 doubles)."""
    position = (v0 * t - 0.5 * deceleration * t * t, 0.0, 0.0)
    rotation = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)  # tank to world, row by row
    velocity = (v0 - deceleration * t, 0.0, 0.0)
    angular_velocity = (0.0, 0.0, 0.0)
    acceleration = (-deceleration, 0.0, 0.0)
    angular_acceleration = (0.0, 0.0, 0.0)
    return (position + rotation + velocity + angular_velocity + acceleration
            + angular_acceleration)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--port", type=int, required=True)
    parser.add_argument("--token", default="", help="shared token, if the server needs one")
    parser.add_argument("--interval", type=float, default=1e-3, help="exchange interval H [s]")
    parser.add_argument("--intervals", type=int, default=10, help="how many intervals to send")
    parser.add_argument("--deceleration", type=float, default=6.0, help="[m/s^2]")
    parser.add_argument("--timeout", type=float, default=60.0, help="reply timeout [s]")
    parser.add_argument("--trace", action="store_true", help="hex dump every frame")
    args = parser.parse_args()

    conn = Connection(args.host, args.port, args.timeout, args.trace)

    # handshake: version, units, frames, exchange interval, token
    token = args.token.encode()
    conn.send(HELLO, struct.pack("<I8s16sdI", VERSION, b"SI", b"world/tank", args.interval,
                                 len(token)) + token)
    welcome = conn.expect(WELCOME)
    version, = struct.unpack_from("<I", welcome)
    if version != VERSION:
        raise ProtocolError(f"server speaks version {version}, this client {VERSION}")
    interval, time_step, time, mass = struct.unpack_from("<4d", welcome, 8)
    cog = struct.unpack_from("<3d", welcome, 40)
    particles, = struct.unpack_from("<Q", welcome, 136)
    if interval != args.interval:
        raise ProtocolError(f"server accepted H = {interval} s, asked for {args.interval} s")
    print(f"cargo: mass {mass:.3f} kg, centre of gravity {cog} m (tank frame), "
          f"{particles} particles, time step {time_step} s, time {time} s")

    # one advance request and one wrench reply per exchange interval
    v0 = 20.0
    for k in range(args.intervals):
        t0 = time
        t1 = t0 + args.interval
        payload = struct.pack("<Q2d", k + 1, t0, t1)
        payload += struct.pack("<24d", *tank_motion(t0, v0, args.deceleration))
        payload += struct.pack("<24d", *tank_motion(t1, v0, args.deceleration))
        conn.send(ADVANCE, payload)
        reply = conn.expect(WRENCH)
        sequence, time = struct.unpack_from("<Qd", reply)
        force = struct.unpack_from("<3d", reply, 16)
        torque = struct.unpack_from("<3d", reply, 40)
        if sequence != k + 1:
            raise ProtocolError(f"reply to request {sequence}, expected {k + 1}")
        print(f"interval {k + 1}: t = {time:.6f} s, force = ({force[0]:.3f}, {force[1]:.3f}, "
              f"{force[2]:.3f}) N, torque = ({torque[0]:.3f}, {torque[1]:.3f}, "
              f"{torque[2]:.3f}) N m")

    conn.send(SHUTDOWN)
    conn.expect(GOODBYE)
    print("goodbye")


if __name__ == "__main__":
    try:
        main()
    except (ProtocolError, OSError) as e:
        print(f"cosim_client_example: {e}", file=sys.stderr)
        sys.exit(1)
