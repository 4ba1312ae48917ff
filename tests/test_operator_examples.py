"""The published operator examples (shared/reference/gep-reference.md) as tests."""

import numpy as np
import pytest

from emot.gep.genome import Population
from emot.gep.notation import parse_written, spec_for_written, to_written
from emot.gep.recombination import cross_flat, exchange_gene, recombine_at
from emot.gep.transposition import insert_is, insert_ris, move_gene_first


def setup(texts, gene_length, head):
    spec = spec_for_written(texts, head, len(texts[0]) // gene_length)
    assert spec.gene_length == gene_length
    return spec, [parse_written(t, spec) for t in texts]


@pytest.mark.parametrize("parent,gene_length,head,src_gene,src_pos,length,dst,bond,child", [
    ("*-+*a-+a*bbabbaabababQ**+abQbb*aabbaaaabba", 21, 10, 1, 12, 3, 0, 6,
     "*-+*a-bba+babbaabababQ**+abQbb*aabbaaaabba"),
    ("+*+-Q/baaaabbQ+aa*abaaaaba*+-a/-aabbbba", 13, 6, 2, 3, 3, 1, 2,
     "+*+-Q/baaaabbQ+a/-abaaaaba*+-a/-aabbbba"),
    ("/cQQ*b+bccabdaaQb/Qdd-dcbdbadd-*dQc+bccaabaad", 15, 7, 2, 3, 3, 1, 2,
     "/cQQ*b+bccabdaaQbQc+/Qdcbdbadd-*dQc+bccaabaad"),
])
def test_is(parent, gene_length, head, src_gene, src_pos, length, dst, bond, child):
    spec, (genes,) = setup([parent], gene_length, head)
    out = insert_is(genes, head, src_gene * gene_length + src_pos, length, dst, bond)
    assert to_written(spec, out) == child


@pytest.mark.parametrize("parent,gene_length,head,gene,position,length,child", [
    ("-ba*+-+-Q/abababbbaaaQ*b/+bbabbaaaaaaaabbb", 21, 10, 1, 4, 3,
     "-ba*+-+-Q/abababbbaaa+bbQ*b/+bbaaaaaaaabbb"),
    ("*Q/+b*bababaaQ*aQ*QaaababaQa*/+abbbaaab", 13, 6, 0, 2, 3,
     "/+b*Q/bababaaQ*aQ*QaaababaQa*/+abbbaaab"),
    ("*a/cadQcabcdaca*aQb/ccccbbaaca/*c-Qd+abccdabb", 15, 7, 2, 3, 2,
     "*a/cadQcabcdaca*aQb/ccccbbaaca-Q/*c-Qabccdabb"),
    ("*-bQ/++/babbabbba//Q*baa+bbbabbbbb", 17, 8, 0, 3, 3,
     "Q/+*-bQ/babbabbba//Q*baa+bbbabbbbb"),
])
def test_ris(parent, gene_length, head, gene, position, length, child):
    spec, (genes,) = setup([parent], gene_length, head)
    out = insert_ris(genes, head, spec.n_functions, gene, position, length)
    assert to_written(spec, out) == child


def test_ris_scans_forward_to_a_function_and_does_nothing_without_one():
    spec, (genes,) = setup(["ab+abbb"], 7, 3)
    out = insert_ris(genes, 3, spec.n_functions, 0, 0, 2)
    assert to_written(spec, out) == "+aaabbb"  # scanned from 'a' to '+', copied '+a'
    spec, (genes,) = setup(["abaabbb"], 7, 3)
    assert to_written(spec, insert_ris(genes, 3, spec.n_functions, 0, 0, 2)) == "abaabbb"


def test_gene_transposition():
    spec, (genes,) = setup(["*a-*abbab-QQ/aaabbQ+abababb"], 9, 4)
    (out,) = move_gene_first([genes], 1)
    assert to_written(spec, out) == "-QQ/aaabb*a-*abbabQ+abababb"


def population(genes_list):
    g = np.stack(genes_list)
    return Population(g, np.zeros((*g.shape[:2], 0), np.int16), np.zeros((*g.shape[:2], 0)))


@pytest.mark.parametrize("a,b,gene_length,head,cuts,child_a,child_b", [
    ("-b+Qbbabb/aQbbbaab", "/-a/ababb-ba-abaaa", 9, 4, [3],
     "-b+/ababb-ba-abaaa", "/-aQbbabb/aQbbbaab"),
    ("+*a*bbcccac*baQ*acabab", "*cbb+cccbcc++**bacbaab", 11, 5, [7, 14],
     "+*a*bbccbcc++*Q*acabab", "*cbb+ccccac*ba*bacbaab"),
])
def test_one_and_two_point(a, b, gene_length, head, cuts, child_a, child_b):
    spec, (ga, gb) = setup([a, b], gene_length, head)
    oa, ob = cross_flat(ga.reshape(-1), gb.reshape(-1), cuts)
    assert (to_written(spec, oa), to_written(spec, ob)) == (child_a, child_b)
    out = recombine_at(population([ga, gb]), 0, 1, cuts)  # the kernel evolution uses
    assert (to_written(spec, out.genes[0]), to_written(spec, out.genes[1])) == (child_a, child_b)


def test_gene_recombination():
    a, b = "/aa-abaaa/a*bbaaab/Q*+aaaab", "/-*/abbabQ+aQbabaa-Q/Qbaaba"
    spec, (ga, gb) = setup([a, b], 9, 4)
    out = exchange_gene(population([ga, gb]), 0, 1, 1)
    assert to_written(spec, out.genes[0]) == "/aa-abaaaQ+aQbabaa/Q*+aaaab"
    assert to_written(spec, out.genes[1]) == "/-*/abbab/a*bbaaab-Q/Qbaaba"


@pytest.mark.parametrize("seed", range(20))
def test_kernel_recombination_matches_the_flat_oracle(seed):
    """Cutting gene by gene (head, tail, Dc) equals cutting the flat chromosome, and each
    gene's constants go with the first position of its Dc."""
    rng = np.random.default_rng(seed)
    n_genes, length, d, c = 3, 7, 4, 5
    genes = rng.integers(0, 9, (2, n_genes, length)).astype(np.int16)
    dc = rng.integers(0, c, (2, n_genes, d)).astype(np.int16)
    consts = rng.normal(size=(2, n_genes, c))
    pop = Population(genes, dc, consts)
    total = n_genes * (length + d)
    cuts = sorted(rng.choice(np.arange(1, total), int(rng.integers(1, 3)), replace=False))
    out = recombine_at(pop, 0, 1, [int(k) for k in cuts])
    flat = [np.concatenate([genes[k], dc[k]], axis=1).reshape(-1) for k in (0, 1)]
    fa, fb = cross_flat(flat[0], flat[1], [int(k) for k in cuts])
    got = np.concatenate([out.genes[0], out.dc[0]], axis=1).reshape(-1)
    assert np.array_equal(got, fa)
    assert np.array_equal(np.concatenate([out.genes[1], out.dc[1]], axis=1).reshape(-1), fb)
    for g in range(n_genes):
        first_dc = g * (length + d) + length
        swapped = sum(first_dc >= k for k in cuts) % 2 == 1
        assert np.array_equal(out.constants[0, g], consts[1 if swapped else 0, g])
