exec(open('t18.py').read().split('if __name__')[0])
for e in range(1046,1068,2):
    q=[list(p) for p in pts]; q[2][0]=2.0**-e
    o=fillin3(*q,rr,rr,rr,rr)
    row=[o[1][2]]
    for n in ('pm1','pm7','pmA'):
        try: row.append(mk(R[n])(q,2))
        except ZeroDivisionError: row.append(None)
    print(e,row)
