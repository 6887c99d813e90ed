import json, re, sys
from collections import Counter
sys.path.insert(0,'/work/wt/lead13')
from extract_chat.language.second_reading import _NOT_THIS_BUT_THAT, FINDINGS, ABSENT
def allowed(r):
    return r['reason'] in ('low_confidence','opposites','unclear_part','unsupported')
for T in (0.6,0.7,0.8,0.9):
  for f in ["asked_scope_report12.jsonl.json","asked_scope_report11.jsonl.json"]:
    rows=json.load(open(f))
    gain=wrong=mustnot=0; bad=[]
    for r in rows:
        if not allowed(r) or not r['top']: continue
        if r['rl']!=r['top'].split(':')[0] or r['rp']<T: continue
        if _NOT_THIS_BUT_THAT.search(r['u'].lower()): continue
        if r['exp'] is None:
            mustnot+=1; bad.append(('MUSTNOT',r['reason'],r['rl'],r['rp'],r['u'][:90]))
        elif r['exp']==r['top']: gain+=1
        else: wrong+=1; bad.append(('WRONG',r['reason'],r['rl'],r['exp'],r['u'][:90]))
    print(T,f[6:20],"gain",gain,"wrong",wrong,"mustnot",mustnot)
    if T==0.8:
        for b in bad: print("   ",b)
