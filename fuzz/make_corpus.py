#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Seed corpora for the fuzz targets: sample_data/, fuzz/seeds/ and slices (a few KB, cut at line
ends) of the shared recordings in ../shared/data. Usage: make_corpus.py SOURCE_DIR SHARED_DATA OUT_DIR"""
import glob
import hashlib
import json
import os
import sys

SLICE = 4096


def slices(path, count=3):
    """The first SLICE bytes and `count - 1` slices further in, each cut to whole lines."""
    size = os.path.getsize(path)
    out = []
    with open(path, 'rb') as f:
        for k in range(count):
            start = 0 if k == 0 else size * k // count
            f.seek(start)
            data = f.read(SLICE + 512)
            if start > 0:
                data = data[data.find(b'\n') + 1:]
            data = data[:SLICE]
            if b'\n' in data:
                data = data[:data.rfind(b'\n') + 1]
            if data:
                out.append(data)
    return out


def whole(path):
    with open(path, 'rb') as f:
        return [f.read()]


def small_geojson(path, features=3):
    with open(path, encoding='utf-8') as f:
        j = json.load(f)
    out = []
    for k in range(0, min(len(j.get('features', [])), 3 * features), features):
        part = {'type': 'FeatureCollection', 'features': j['features'][k:k + features]}
        out.append(json.dumps(part).encode())
    return out


def main():
    src, shared, out = sys.argv[1:4]
    corpora = {}

    def add(target, datas):
        d = corpora.setdefault(target, [])
        d.extend(x for x in datas if x)

    def files(pattern, root=src):
        return sorted(glob.glob(os.path.join(root, pattern), recursive=True))

    for p in files('sample_data/**/walk.txt'):
        add('ipin_log', slices(p, 2))
    for p in files('ipin2023-t3/*.txt', shared) + files('bench/ipin2023-t3/*repetition01.txt', shared):
        if 'README' not in p:
            add('ipin_log', slices(p))
    for p in files('msilc2020-site1-f1/5*.txt', shared) + files('bench/msilc2020/*/5*.txt', shared)[:6]:
        add('msilc_trace', slices(p, 2))
    for p in files('phyphox-hallway-loop', shared):
        parts = [slices(os.path.join(p, n), 2) for n in ('Accelerometer.csv', 'Gyroscope.csv', 'Magnetometer.csv')]
        for k in range(2):
            add('phyphox_folder', [b'\f'.join(part[k] for part in parts)])
            add('phyphox_folder', [b'\f'.join(part[k] for part in parts[:2])])
    for p in files('sample_data/**/project.headway') + files('sample_data/**/lesson.headway'):
        add('project', whole(p))
    for p in files('sample_data/**/plan.json'):
        add('plan', whole(p))
    for p in files('**/geojson_map.json', shared)[:4]:
        add('geojson_floor', small_geojson(p))
    for p in files('fuzz/seeds/walls_image/*'):
        add('walls_image', whole(p))
    for p in files('bench/walks.csv', shared) + files('fuzz/seeds/walk_manifest/*'):
        add('walk_manifest', whole(p))
    for t in ('headway_csv', 'heading_steps_csv', 'sensor_logger_folder', 'brought_trajectory', 'phyphox_reply'):
        for p in files(f'fuzz/seeds/{t}/*'):
            add(t, whole(p))
    # The detector sees a few of everything that is a file.
    for t in ('ipin_log', 'msilc_trace', 'headway_csv', 'heading_steps_csv', 'plan'):
        add('format_detector', corpora.get(t, [])[:4])

    for target, datas in sorted(corpora.items()):
        d = os.path.join(out, target)
        os.makedirs(d, exist_ok=True)
        for data in datas:
            name = hashlib.sha1(data).hexdigest()
            with open(os.path.join(d, name), 'wb') as f:
                f.write(data)
        print(f'{target}: {len(datas)} seeds, {sum(map(len, datas))} bytes')


if __name__ == '__main__':
    main()
