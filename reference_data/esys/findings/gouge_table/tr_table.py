# gdb python: neighbour-table calls (constructor with its box, spacing, circ list and border; grid;
# inserts with their cell ranges and table; clones; resizes; with UNV=1 the queries and their table).
# From packer_fitters/tr_table.py; a BoundingBox is read as 8 bytes then min, max (7 doubles).
import gdb, struct, json, os
OUT = open(os.environ.get('TRACE_OUT', 'table.jsonl'), 'w')
def mem(addr, n): return bytes(gdb.selected_inferior().read_memory(addr, n))
def reg(name): return int(gdb.selected_frame().read_register(name))
def xmm(i): return float(gdb.selected_frame().read_register('xmm%d' % i)['v2_double'][0])
def vec3(a): return list(struct.unpack('3d', mem(a, 24)))
def sphere(a):
    b = mem(a, 56); d = struct.unpack('7d', b)
    return {'p': list(d[1:4]), 'r': d[4], 'id': struct.unpack('2i', b[48:56])[0]}
def vbool(a):
    p, off, e, eo = struct.unpack('QQQQ', mem(a, 32))
    off &= 0xffffffff; eo &= 0xffffffff
    n = (e - p) * 8 + eo
    if n > 64: return ["n", n]
    w = mem(p, max(8, (n + 7)//8)) if n else b''
    return [bool(w[i//8] >> (i%8) & 1) for i in range(n)]
def emit(o): OUT.write(json.dumps(o) + '\n')
LAST = {}
def dup(key):
    sp = reg('rsp')
    if LAST.get(key) == sp: return True
    LAST[key] = sp; return False
T = 'esys::lsm::%sNeighbourTable<esys::lsm::SimpleSpherePy>::%s'
class BP(gdb.Breakpoint):
    def __init__(self, loc, f):
        super().__init__(loc, internal=True); self.f = f
    def stop(self):
        if not dup(self.location):
            LAST.clear(); LAST[self.location] = reg('rsp')
            emit(self.f())
        return False
BP(T % ('', 'insertInTable'), lambda: {'ev': 'iit', 'this': reg('rdi'), 's': sphere(reg('rsi')), 'lo': list(struct.unpack('3q', mem(reg('rdx'), 24))), 'hi': list(struct.unpack('3q', mem(reg('rcx'), 24)))})
BP(T % ('Circular', 'insertClone'), lambda: {'ev': 'clone', 's': sphere(reg('rsi')), 'shift': vec3(reg('rdx'))})
BP(T % ('Circular', 'insert'), lambda: {'ev': 'cins', 's': sphere(reg('rsi'))})
BP(T % ('', 'clearAndRecomputeGrid'), lambda: {'ev': 'grid', 'this': reg('rdi'), 'bbox': list(struct.unpack('7d', mem(reg('rsi'), 56)))[1:], 'sp': xmm(0)})
BP(T % ('Circular', 'CircularNeighbourTable'), lambda: {'ev': 'ctor', 'this': reg('rdi'), 'circ': vbool(reg('rdx')), 'bbox': list(struct.unpack('7d', mem(reg('rsi'), 56)))[1:], 'sp': xmm(0), 'border': xmm(1)})
BP(T % ('Circular', 'resize'), lambda: {'ev': 'cresize', 'this': reg('rdi'), 'bbox': list(struct.unpack('7d', mem(reg('rsi'), 56)))[1:], 'a': xmm(0), 'b': xmm(1)})
RETBP = {}; PENDING = {}
class RetBP(gdb.Breakpoint):
    def stop(self):
        h = PENDING.pop((reg('pc'), reg('rsp')), None)
        if h: h()
        return False
def on_return(handler):
    sp = reg('rsp'); ret = struct.unpack('Q', mem(sp, 8))[0]
    if ret not in RETBP: RETBP[ret] = RetBP('*%d' % ret, internal=True)
    PENDING[(ret, sp + 8)] = handler
def vecp(addr):
    b, e, c = struct.unpack('3Q', mem(addr, 24))
    ptrs = struct.unpack('%dQ' % ((e - b) // 8), mem(b, e - b)) if e > b else []
    return [sphere(p) for p in ptrs]
class UNV(gdb.Breakpoint):
    def stop(self):
        if dup('unv'): return False
        slot = reg('rdi'); th = reg('rsi'); P = vec3(reg('rdx')); rad = xmm(0)
        def h():
            LAST.pop('unv', None)
            emit({'ev': 'unv', 'this': th, 'P': P, 'rad': rad, 'res': [[s['p'], s['r']] for s in vecp(slot)]})
        on_return(h)
        return False
if os.environ.get('UNV'):
    UNV(T % ('', 'getUniqueNeighbourVector'), internal=True)

BP(T % ('', 'resize'), lambda: {'ev': 'resize', 'this': reg('rdi'), 'bbox': list(struct.unpack('7d', mem(reg('rsi'), 56)))[1:], 'a': xmm(0)})
