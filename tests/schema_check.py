# Validates every spec in a folder against gearlab's JSON Schema (draft-07), with a YAML 1.2 reading of
# floats like 1.0e8 (PyYAML reads YAML 1.1). Usage: schema_check.py SCHEMA SPECS_DIR; exit 1 on an invalid spec.
import json, yaml, glob, re, sys, jsonschema
class L(yaml.SafeLoader): pass
L.add_implicit_resolver('tag:yaml.org,2002:float', re.compile(r'^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$'), list('-+0123456789.'))
s=json.load(open(sys.argv[1]))
jsonschema.Draft7Validator.check_schema(s)
v=jsonschema.Draft7Validator(s)
bad=0
for f in sorted(glob.glob(sys.argv[2] + "/*.yaml")):
    d=yaml.load(open(f),Loader=L)
    errs=list(v.iter_errors(d))
    if errs:
        bad+=1
        for e in errs[:3]:
            print(f, list(e.path), e.message[:300])
            for c in sorted(e.context or [], key=lambda c: len(list(c.path)))[:0]: print('   ', list(c.path), c.message[:200])
# The schema must also reject what gearlab rejects: an unknown key and an unknown analysis kind.
d=yaml.load(open(sorted(glob.glob(sys.argv[2] + "/*.yaml"))[0]),Loader=L)
d['gear']['carrier']['mas']=1.0
if v.is_valid(d): print("the schema accepts an unknown key"); bad+=1
d=yaml.load(open(sorted(glob.glob(sys.argv[2] + "/*.yaml"))[0]),Loader=L)
d['analyses'][0]['kind']='modall'
if v.is_valid(d): print("the schema accepts an unknown kind"); bad+=1
print(f"{bad} problem(s)" if bad else "every spec validates against the schema, and bad keys and kinds are rejected")
sys.exit(1 if bad else 0)
