# Validates every golden results.json against gearlab's results schema (draft-07) with Python's jsonschema,
# an implementation independent of gearlab's. Usage: results_schema_check.py SCHEMA REPORTS_DIR.
import glob, json, sys, jsonschema
s = json.load(open(sys.argv[1]))
jsonschema.Draft7Validator.check_schema(s)
v = jsonschema.Draft7Validator(s)
files = sorted(glob.glob(sys.argv[2] + "/*/results.json"))
bad = 0
for f in files:
    errs = list(v.iter_errors(json.load(open(f))))
    if errs:
        bad += 1
        e = jsonschema.exceptions.best_match(errs)
        print(f, list(e.path)[:8], e.message[:300])
# It must also reject what it should: an unknown field.
d = json.load(open(files[0]))
d["analyses"][0]["no_such_field"] = 1
if v.is_valid(d):
    print("the results schema accepts an unknown field"); bad += 1
print(f"{bad} problem(s)" if bad else f"every golden results.json ({len(files)}) validates against the results schema")
sys.exit(1 if bad else 0)
