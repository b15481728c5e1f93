#!/usr/bin/env python3
# Usage: python3 tools/bench/scripts/sampling_error.py BENCH_OUT/gt-cache
# Light-sampling error alone: RMSE of the matched reference (V of MVR's own
# samples, traced exactly) against the converged one, over the same pixels.
import glob, struct, math, sys
def read_pfm(path):
    with open(path,'rb') as f:
        assert f.readline().strip()==b'Pf'
        w,h=map(int,f.readline().split()); scale=float(f.readline())
        data=struct.unpack(('<' if scale<0 else '>')+'f'*(w*h), f.read(4*w*h))
    return w,h,data
cache=sys.argv[1]
conv=None; matched={}
for key in glob.glob(cache+'/*.key'):
    lines=open(key).read().split('\n')
    mode=[l for l in lines if l.startswith('mode')][0].split()[1]
    pfm=key[:-4]+'.pfm'
    if mode=='converged': conv=read_pfm(pfm)
    else:
        n=int([l for l in lines if l.startswith('samples')][0].split()[1])
        matched[n]=read_pfm(pfm)
w,h,c=conv
for n in sorted(matched):
    _,_,m=matched[n]
    s=0;k=0
    for a,b in zip(m,c):
        if math.isnan(a) or math.isnan(b): continue
        s+=(a-b)**2;k+=1
    print(n, round(math.sqrt(s/k),5))
