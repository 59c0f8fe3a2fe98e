# Code generation: model/generated/<name>.py from the SymPy derivations.
# The generated modules are committed; this rule regenerates them when a derivation changes.
# A target whose file already carries the same input and code-generator hashes is only
# touched (the cache), so an edit to one derivation rewrites only the modules it changes.
# Figure rules list the generated modules they import as inputs; nothing is added to
# PAPER_OUTPUTS here.

# The targets are the committed modules' names, read without importing SymPy at every parse
# (tests/test_codegen.py holds them equal to derivations.generate.TARGETS).
CODEGEN_TARGETS = sorted(p.stem for p in Path(workflow.basedir, "model/generated").glob("*.py")
                         if p.stem != "__init__")  # fmt: skip


rule codegen:
    input:
        package_code("derivations"),
    output:
        "model/generated/{name}.py",
    wildcard_constraints:
        name="|".join(sorted(CODEGEN_TARGETS)),
    log:
        "logs/codegen/{name}.log",
    benchmark:
        "logs/benchmarks/codegen/codegen/{name}.tsv"
    conda:
        "../envs/paper.yaml"
    threads: 1
    resources:
        mem_mb=2000,
    shell:
        "python -m derivations.generate {wildcards.name} 2> {log}"
