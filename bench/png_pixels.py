#!/usr/bin/env python3
"""Decodes 8-bit RGB (colour type 2) and palette (colour type 3) PNGs with nothing but zlib,
as a viewer would, to check harris-vp's frame PNGs: every chunk's CRC, the zlib stream, each
row's filter. Prints a PNG's size, colour type and distinct colours, or with --same A B the
first difference of two PNGs' decoded pixels (exit status 1 when they differ).

  bench/png_pixels.py FILE.png ...
  bench/png_pixels.py --same A.png B.png     (or two folders: every *.png below them)
"""
import os, struct, sys, zlib


def decode(path):
    data = open(path, 'rb').read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise ValueError(f'{path}: not a PNG')
    pos, idat, plte, ihdr = 8, [], None, None
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        (crc,) = struct.unpack('>I', data[pos + 8 + n:pos + 12 + n])
        if zlib.crc32(kind + body) != crc:
            raise ValueError(f'{path}: bad CRC in {kind}')
        if kind == b'IHDR': ihdr = struct.unpack('>IIBBBBB', body)
        elif kind == b'PLTE': plte = body
        elif kind == b'IDAT': idat.append(body)
        pos += 12 + n
        if kind == b'IEND': break
    w, h, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or ctype not in (2, 3) or interlace:
        raise ValueError(f'{path}: not 8-bit RGB or palette, or interlaced')
    bpp = 3 if ctype == 2 else 1
    raw, stride = zlib.decompress(b''.join(idat)), 1 + bpp * w
    if len(raw) != stride * h:
        raise ValueError(f'{path}: {len(raw)} bytes of rows, not {stride * h}')
    rows, prev = [], bytes(bpp * w)
    for r in range(h):
        f, line = raw[r * stride], bytearray(raw[r * stride + 1:(r + 1) * stride])
        for i in (range(len(line)) if f else ()):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], (prev[i - bpp] if i >= bpp else 0)
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
            elif f != 0: raise ValueError(f'{path}: filter {f}')
        rows.append(bytes(line)); prev = line
    pixels = b''.join(rows)
    if ctype == 3:
        if plte is None or len(plte) % 3:
            raise ValueError(f'{path}: palette image without a valid PLTE')
        if max(pixels) * 3 >= len(plte):
            raise ValueError(f'{path}: index beyond the palette')
        pixels = b''.join(plte[3 * i:3 * i + 3] for i in pixels)
    return w, h, ctype, pixels


def pngs(path):
    if os.path.isdir(path):
        return sorted(os.path.relpath(os.path.join(d, f), path)
                      for d, _, fs in os.walk(path) for f in fs if f.endswith('.png'))
    return ['']


def main(args):
    if args[:1] == ['--same']:
        a, b = args[1:3]
        names, bad = pngs(a), 0
        if names != pngs(b):
            print('the two sides have different PNG files'); return 1
        for n in names:
            pa, pb = os.path.join(a, n) if n else a, os.path.join(b, n) if n else b
            da, db = decode(pa), decode(pb)
            if da[:2] != db[:2] or da[3] != db[3]:
                print(f'{n or pa}: decoded pixels differ'); bad += 1
        print(f'{len(names)} PNGs compared, {bad} differ')
        return 1 if bad else 0
    for p in args:
        w, h, ctype, pixels = decode(p)
        colours = len({pixels[i:i + 3] for i in range(0, len(pixels), 3)})
        print(f'{p}: {os.path.getsize(p)} B, {w}x{h}, colour type {ctype}, {colours} colours')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
