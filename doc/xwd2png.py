#!/usr/bin/env python3
"""Converts Xvfb's -fbdir screen file (XWD, 24/32-bit TrueColor) to PNG, optionally cropped.
usage: xwd2png.py SCREEN_FILE OUT.png [x y w h]"""
import struct, sys, zlib

def read_xwd(path):
    data = open(path, 'rb').read()
    header = struct.unpack('>25I', data[:100])
    header_size, version, fmt, depth, width, height = header[:6]
    byte_order, bpp, bytes_per_line, ncolors = header[7], header[11], header[12], header[19]
    red_mask, green_mask, blue_mask = header[15:18]
    offset = header_size + 12 * ncolors
    assert bpp == 32, bpp
    pixels = data[offset:offset + bytes_per_line * height]
    return width, height, bytes_per_line, byte_order, pixels

def to_png(width, height, rows):
    raw = b''.join(b'\x00' + r for r in rows)
    def chunk(tag, body):
        c = struct.pack('>I', len(body)) + tag + body
        return c + struct.pack('>I', zlib.crc32(tag + body) & 0xffffffff)
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, 8, 2, 0, 0, 0))
            + chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b''))

w, h, bpl, order, px = read_xwd(sys.argv[1])
x0, y0, cw, ch = (int(v) for v in sys.argv[3:7]) if len(sys.argv) >= 7 else (0, 0, w, h)
rows = []
for y in range(y0, y0 + ch):
    line = px[y * bpl + 4 * x0: y * bpl + 4 * (x0 + cw)]
    # LSBFirst (0): B G R X per pixel
    if order == 0:
        rgb = bytearray(3 * cw); rgb[0::3] = line[2::4]; rgb[1::3] = line[1::4]; rgb[2::3] = line[0::4]
    else:
        rgb = bytearray(3 * cw); rgb[0::3] = line[1::4]; rgb[1::3] = line[2::4]; rgb[2::3] = line[3::4]
    rows.append(bytes(rgb))
open(sys.argv[2], 'wb').write(to_png(cw, ch, rows))
print(w, h)
