"""A minimal, independent reader of .telarrec recordings (format 1.x), in plain Python.

It follows core/recording/RecordingFormat.h byte for byte, so it doubles as a check that
the format is documented well enough to be read without Telar's C++ code.
"""
import struct
import zlib

HEADER = struct.Struct("<8sHHIHHIII")  # 32 bytes
CHUNK = struct.Struct("<4sIIIII")      # 24 bytes


class Reader:
    def __init__(self, data):
        self.data, self.pos = data, 0

    def take(self, n):
        if self.pos + n > len(self.data):
            raise ValueError("short read")
        b = self.data[self.pos:self.pos + n]
        self.pos += n
        return b

    def u8(self):
        return self.take(1)[0]

    def u32(self):
        return struct.unpack("<I", self.take(4))[0]

    def f32(self):
        return struct.unpack("<f", self.take(4))[0]

    def f64(self):
        return struct.unpack("<d", self.take(8))[0]

    def string(self):
        return self.take(self.u32()).decode("utf-8")


def read(path):
    """Returns dict(fps, scene, cloths=[dict(name, vertices, triangles)], bodies, frames=[
    dict(time, cloths=[[(x, y, z), ...]], bodies=[(x, y, z, r)])])."""
    data = open(path, "rb").read()
    magic, major, minor, endian, fsize, hsize, _flags, _res, hcrc = HEADER.unpack_from(data, 0)
    if magic != b"TELARREC" or major != 1 or endian != 0x01020304 or fsize != 4:
        raise ValueError("%s: not a little-endian Telar recording 1.x" % path)
    if zlib.crc32(data[:28]) != hcrc:
        raise ValueError("%s: header checksum mismatch" % path)
    rec = {"cloths": [], "bodies": [], "frames": []}
    pos = hsize
    while pos + CHUNK.size <= len(data):
        tag, length, count, _seq, pcrc, chcrc = CHUNK.unpack_from(data, pos)
        if zlib.crc32(data[pos:pos + 20]) != chcrc:
            raise ValueError("chunk header checksum mismatch at %d" % pos)
        payload = data[pos + CHUNK.size:pos + CHUNK.size + length]
        if len(payload) < length or zlib.crc32(payload) != pcrc:
            raise ValueError("chunk at %d is damaged" % pos)
        r = Reader(payload)
        if tag == b"META":
            rec["app"], rec["scene"] = r.string(), r.string()
            rec["fps"], rec["dt"] = r.f64(), r.f64()
        elif tag == b"TOPO":
            for _ in range(r.u32()):
                name = r.string()
                _w, _h, n = r.u32(), r.u32(), r.u32()
                tris = [(r.u32(), r.u32(), r.u32()) for _ in range(r.u32())]
                uvs = [(r.f32(), r.f32()) for _ in range(n)]
                r.string(), r.string(), r.u8()  # texture, colour, double-sided
                rec["cloths"].append({"name": name, "vertices": n, "triangles": tris,
                                      "uvs": uvs})
            rec["bodies"] = [(r.string(), r.string(), r.string())[0] for _ in range(r.u32())]
        elif tag == b"FRMS":
            for _ in range(count):
                start = r.pos
                frame = {"time": r.f64(), "step": struct.unpack("<Q", r.take(8))[0]}
                r.take(8)  # kinetic energy, strain
                frame["cloths"] = []
                for c in rec["cloths"]:
                    flat = struct.unpack("<%df" % (3 * c["vertices"]), r.take(12 * c["vertices"]))
                    frame["cloths"].append([flat[i:i + 3] for i in range(0, len(flat), 3)])
                frame["bodies"] = [struct.unpack("<4f", r.take(16)) for _ in rec["bodies"]]
                if zlib.crc32(payload[start:r.pos]) != r.u32():
                    raise ValueError("frame checksum mismatch")
                rec["frames"].append(frame)
        elif tag == b"END ":
            rec["finished"] = True
            break
        pos += CHUNK.size + length
    return rec
