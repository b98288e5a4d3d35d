import sys,re,collections,statistics as S
rows=collections.defaultdict(dict)
for f in sys.argv[1:]:
  for l in open(f):
    p=l.split(); m,s,k,sd,r,w=p[:6]
    ll=re.search(r'll_expanded=(\d+)',l)
    rows[(m,s,k,w)][(r,sd)]=int(ll.group(1)) if ll and p[6]=='solved' else 10**9
A=[];B=[];C=[]
for key,d in rows.items():
  seeds=sorted({sd for _,sd in d}); fixed=sorted({r for r,_ in d if r not in('adaptive','focal')})
  seeds=[sd for sd in seeds if all((r,sd) in d for r in fixed+['adaptive'])]
  med={r:S.median([d[(r,sd)] for sd in seeds]) for r in fixed}
  rb=min(med,key=med.get)
  for sd in seeds:
    o=min(d[(r,sd)] for r in fixed)
    A.append(d[('adaptive',sd)]/o); B.append(d[(rb,sd)]/o); C.append(d[('5',sd)]/o)
  print(*key,"best-by-median r",rb, "adaptive med / best-r med %.2f"%(S.median([d[('adaptive',sd)] for sd in seeds])/med[rb]), "r5 med / best-r med %.2f"%(med['5']/med[rb]))
print("runs",len(A))
print("median adaptive/oracle(seed) %.2f  median bestr/oracle(seed) %.2f  median r5/oracle(seed) %.2f"%(S.median(A),S.median(B),S.median(C)))
