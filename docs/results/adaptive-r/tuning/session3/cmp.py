import sys,re,collections,statistics as S
rows=collections.defaultdict(dict)
for f in sys.argv[1:]:
  for l in open(f):
    p=l.split(); m,s,k,sd,r,w=p[:6]
    ll=re.search(r'll_expanded=(\d+)',l)
    rows[(m,s,k,w)][(r,sd)]=int(ll.group(1)) if ll and p[6]=='solved' else 10**8
vars_=sorted({r for d in rows.values() for r,_ in d if not r.replace('.','').isdigit() and r!='inf'})
print("instance", "best-by-median", *vars_, "(median LL over seeds / best fixed r's median)")
agg=collections.defaultdict(list); agg5=collections.defaultdict(list)
for key,d in rows.items():
  seeds=sorted({sd for _,sd in d})
  fixed=sorted({r for r,_ in d if r.replace('.','').isdigit() or r=='inf'})
  med={r:S.median([d.get((r,sd),10**8) for sd in seeds]) for r in fixed}
  rb=min(med,key=med.get)
  out=[]
  for v in vars_:
    mv=S.median([d.get((v,sd),10**8) for sd in seeds]); out.append("%.2f"%(mv/med[rb])); agg[v].append(mv/med[rb]); agg5[v].append(mv/med['5'])
  print(*key,rb,*out, " r5 %.2f"%(med['5']/med[rb]))
for v in vars_: print(v,"median/best %.2f"%S.median(agg[v]),"median/r5 %.2f"%S.median(agg5[v]),"beats r5",sum(x<0.95 for x in agg5[v]),"loses",sum(x>1.05 for x in agg5[v]))
