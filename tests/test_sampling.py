import pytest
import torch

from kigras_sumo.sampling import SamplingConfig, sample, top_k_filter, top_p_filter


def test_top_p_keeps_the_smallest_set_reaching_p():
    logits = torch.log(torch.tensor([[0.5, 0.3, 0.15, 0.05]]))
    kept = torch.isfinite(top_p_filter(logits, 0.8))
    assert kept.tolist() == [[True, True, False, False]]
    assert torch.isfinite(top_p_filter(logits, 0.81)).sum() == 3
    assert torch.isfinite(top_p_filter(logits, 1.0)).all()


def test_top_k_and_greedy():
    logits = torch.tensor([[1.0, 3.0, 2.0, 0.0]])
    assert torch.isfinite(top_k_filter(logits, 2)).tolist() == [[False, True, True, False]]
    assert sample(logits, SamplingConfig(mode="greedy")).item() == 1


def test_seeded_sampling_is_reproducible_and_follows_the_distribution():
    logits = torch.log(torch.tensor([0.7, 0.2, 0.1])).expand(20000, 3)
    a = sample(logits, SamplingConfig(mode="sample"), torch.Generator().manual_seed(1))
    b = sample(logits, SamplingConfig(mode="sample"), torch.Generator().manual_seed(1))
    assert torch.equal(a, b)
    freq = torch.bincount(a, minlength=3).float() / len(a)
    assert torch.allclose(freq, torch.tensor([0.7, 0.2, 0.1]), atol=0.02)
    nucleus = sample(logits, SamplingConfig(top_p=0.85), torch.Generator().manual_seed(1))
    assert set(nucleus.tolist()) == {0, 1}


def test_bad_config():
    with pytest.raises(ValueError):
        SamplingConfig(mode="beam")
    with pytest.raises(ValueError):
        SamplingConfig(top_p=0.0)


def _reference_top_p(logits: torch.Tensor, p: float) -> torch.Tensor:
    """The definition, by a full sort: the kept mask of the smallest prefix of mass ≥ p."""
    probs = torch.softmax(logits, -1)
    sp, order = probs.sort(-1, descending=True)
    keep_sorted = sp.cumsum(-1) - sp < p
    keep_sorted[:, 0] = True
    return torch.zeros_like(probs, dtype=torch.bool).scatter(-1, order, keep_sorted)


def test_the_fast_nucleus_is_the_full_sort_one_flat_and_peaked_rows_alike():
    gen = torch.Generator().manual_seed(0)
    peaked = torch.randn(30, 3969, generator=gen) * 4.0  # mass in a few actions
    flat = torch.randn(30, 3969, generator=gen) * 0.1  # p needs > 256 candidates
    logits = torch.cat([peaked, flat])
    for p in (0.5, 0.95):
        fast = torch.isfinite(top_p_filter(logits, p))
        assert torch.equal(fast, _reference_top_p(logits, p))
    assert torch.isfinite(top_p_filter(flat, 0.95)).sum(-1).min() > 256
    masked = peaked.clone()
    masked[:, 100:] = float("-inf")  # a guard's mask: zero-probability entries stay out
    fast = torch.isfinite(top_p_filter(masked, 1.0))
    assert fast[:, :100].all() and not fast[:, 100:].any()


def test_sampled_actions_stay_in_the_nucleus_and_follow_it():
    gen = torch.Generator().manual_seed(3)
    logits = torch.cat([torch.randn(1, 3969, generator=gen) * 4.0,
                        torch.randn(1, 3969, generator=gen) * 0.1])
    many = logits.repeat_interleave(4000, 0)
    got = sample(many, SamplingConfig(top_p=0.9), torch.Generator().manual_seed(1))
    kept = _reference_top_p(logits, 0.9)
    assert kept[0, got[:4000]].all() and kept[1, got[4000:]].all()
    probs = torch.softmax(logits[0], -1) * kept[0]
    freq = torch.bincount(got[:4000], minlength=3969).float() / 4000
    top = probs.argsort(descending=True)[:5]
    assert torch.allclose(freq[top], (probs / probs.sum())[top], atol=0.03)


def test_the_lower_bound_at_the_probes_is_torchs_searchsorted_bit_for_bit():
    import numpy as np

    from kigras_sumo.sampling import _descending, _lower_bound

    gen = torch.Generator().manual_seed(3)
    probs = torch.softmax(torch.randn(300, 3969, generator=gen) * 4, -1)
    probs[:50] = torch.where(torch.rand(50, 3969, generator=gen) < 0.9, 0.0, probs[:50])
    probs[50:60] = 0.0  # rows without mass
    probs[60:70, 1::2] = probs[60:70, 0:-1:2]  # ties
    desc = _descending(probs)
    assert torch.equal(desc, probs.sort(-1).values.flip(-1))
    cum = desc.cumsum(-1)
    for p in (0.05, 0.5, 0.95, 1.0):
        target = p * cum[:, -1:]
        found = _lower_bound(cum.numpy(), desc.numpy(), target.numpy()[:, 0])
        assert np.array_equal(found, torch.searchsorted(cum - desc, target)[:, 0].numpy())
    # unsorted rows too: the same probes, the same answer
    rough = torch.rand(40, 100, generator=gen)
    target = torch.rand(40, 1, generator=gen)
    found = _lower_bound(rough.numpy(), np.zeros((40, 100), np.float32), target.numpy()[:, 0])
    assert np.array_equal(found, torch.searchsorted(rough, target)[:, 0].numpy())
