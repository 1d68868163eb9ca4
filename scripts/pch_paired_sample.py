#!/usr/bin/python3
"""What the precompiled headers save (issue 11, CI time), measured in pairs.

    scripts/pch_paired_sample.py BUILD_DIR COUNT [SEED]

BUILD_DIR is a build configured with the precompiled headers (ALPHRED_PCH=ON, no ccache) and
built once (the .gch files must exist). COUNT translation units are drawn at random from its
compile_commands.json; each is compiled twice, back to back, with its precompiled header and
without it (the same command less `-Winvalid-pch -include ...`), output to /dev/null. The CPU
time (user + sys) of each pair is printed and summed. Pairs taken back to back see the same
load, so the ratio holds on a shared machine where whole-build CPU times drift with the load.
Last, each precompiled header's own compile is timed (the cost the build pays once per header).
"""
import glob
import json
import os
import random
import re
import subprocess
import sys
import tempfile


def cpu_seconds(command, cwd):
    before = os.times()
    subprocess.run(command, shell=True, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    after = os.times()
    return (after.children_user - before.children_user) + (after.children_system - before.children_system)


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    path = os.path.join(sys.argv[1], 'compile_commands.json')
    try:
        entries = json.load(open(path))
    except (OSError, ValueError) as e:
        sys.exit('%s: %s' % (path, e))
    with_pch = [e for e in entries if ' -include ' in e['command']]
    if not with_pch:
        sys.exit('%s: no command uses a precompiled header (configure with -DALPHRED_PCH=ON)' % path)
    count = int(sys.argv[2])
    if not 1 <= count <= len(with_pch):
        sys.exit('COUNT: expected 1..%d, got %d' % (len(with_pch), count))
    random.seed(int(sys.argv[3]) if len(sys.argv) == 4 else 1)
    total = {'pch': 0.0, 'plain': 0.0}
    for e in random.sample(with_pch, count):
        command = re.sub(r' -o \S+', ' -o /dev/null', e['command'])
        command = re.sub(r' -MD -MT \S+ -MF \S+', '', command)
        plain = re.sub(r' -Winvalid-pch -include \S+', '', command)
        pch_s = cpu_seconds(command, e['directory'])
        plain_s = cpu_seconds(plain, e['directory'])
        total['pch'] += pch_s
        total['plain'] += plain_s
        print('%-64s pch %6.2f s  plain %6.2f s' % (os.path.relpath(e['file'], sys.argv[1] + '/..')[-64:], pch_s, plain_s),
              flush=True)
    print('%d of %d translation units: with the precompiled header %.1f s, without %.1f s, ratio %.3f' %
          (count, len(entries), total['pch'], total['plain'], total['pch'] / total['plain']))
    # What the headers themselves cost: each host's header compiled once more, into a scratch
    # file (writing the ~150 MB image is part of the cost, so not /dev/null).
    for host in sorted(glob.glob(os.path.join(sys.argv[1], 'CMakeFiles', 'alphred_pch_*.dir'))):
        flags = ' '.join(line.split(' = ', 1)[1].strip() for line in open(os.path.join(host, 'flags.make'))
                         if line.startswith('CXX_') and ' = ' in line)
        header = os.path.join(host, 'cmake_pch.hxx')
        with tempfile.TemporaryDirectory() as scratch:
            command = 'c++ %s -x c++-header -include %s -o %s/h.gch -c %s.cxx' % (flags, header, scratch, header)
            seconds = cpu_seconds(command, sys.argv[1])
        print('%s: the precompiled header itself %.2f s' % (os.path.basename(host), seconds))


if __name__ == '__main__':
    main()
