import pytest
import torch

from kigras_sumo.kvcache import TemporalCache
from kigras_sumo.model import KigrasModel, ModelConfig, StepBatch
from kigras_sumo.parallel import beside_map


def random_batch(b: int, t: int, seed: int = 0, ka: int = 5, m: int = 7, v: int = 3) -> StepBatch:
    g = torch.Generator().manual_seed(seed)
    r = lambda *s: torch.randn(*s, generator=g)  # noqa: E731
    i = lambda hi, *s: torch.randint(0, hi, s, generator=g)  # noqa: E731
    return StepBatch(agent_vectors=r(b, t, ka, 4, 4), agent_velocity=r(b, t, ka, 2),
                     agent_type=i(3, b, t, ka), agent_mask=i(2, b, t, ka).bool(),
                     map_vectors=r(b, t, m, v, 4), vector_mask=i(2, b, t, m, v).bool(),
                     map_type=i(5, b, t, m), map_signal=i(5, b, t, m),
                     map_on_route=i(2, b, t, m).bool(), map_mask=i(2, b, t, m).bool(),
                     prev=i(3970, b, t), step_mask=torch.ones(b, t, dtype=torch.bool))


def test_parameter_count_is_the_papers():
    n = KigrasModel(ModelConfig()).num_parameters()
    assert 650_000 < n < 750_000


def test_forward_loss_and_log_prob():
    torch.manual_seed(0)
    model = KigrasModel(ModelConfig()).eval()
    batch = random_batch(3, 6)
    targets = torch.randint(0, 3969, (3, 6))
    targets[0, 4:] = -1
    logits, loss = model(batch, targets)
    assert logits.shape == (3, 6, 3969) and loss.ndim == 0 and torch.isfinite(loss)
    lp = model.log_prob(batch, targets)
    manual = torch.log_softmax(logits, -1).gather(-1, targets.clamp_min(0)[..., None])[..., 0]
    assert torch.allclose(lp, (manual * (targets >= 0)).sum(-1), atol=1e-5)


def test_steps_only_see_the_past():
    torch.manual_seed(0)
    model = KigrasModel(ModelConfig()).eval()
    a, b = random_batch(2, 6, seed=1), random_batch(2, 6, seed=2)
    mixed = StepBatch(**{k: torch.cat([getattr(a, k)[:, :3], getattr(b, k)[:, 3:]], 1)
                         for k in a.__dict__})
    with torch.no_grad():
        la, lm = model(a)[0], model(mixed)[0]
    assert torch.allclose(la[:, :3], lm[:, :3], atol=1e-5)
    assert not torch.allclose(la[:, 3:], lm[:, 3:], atol=1e-3)


@pytest.mark.parametrize("steps", [5, 12])
def test_kv_cache_equals_full_recompute(steps):
    torch.manual_seed(0)
    cfg = ModelConfig(max_steps=6)
    model = KigrasModel(cfg).eval()
    batch = random_batch(4, steps, seed=3)
    with torch.no_grad():
        h = model.encode(batch)  # (4, T, d)
    with torch.no_grad():
        full = model.decode(h)  # every step sees the W steps up to it, in every layer
    cache = TemporalCache(model, capacity=6)
    rows = torch.tensor([5, 0, 2, 3])  # any slots
    for t in range(steps):
        got = cache.step(model, h[:, t], rows)
        assert torch.allclose(got, full[:, t], atol=1e-5), t


def test_the_last_fusion_layer_computes_the_step_token_only_exactly():
    torch.manual_seed(0)
    blk = KigrasModel(ModelConfig()).fusion[-1]
    x = torch.randn(5, 97, 64)
    mask = torch.rand(5, 97) > 0.3
    mask[:, 0] = True
    torch.testing.assert_close(blk.first_only(x, mask), blk(x, mask)[:, :1], atol=1e-5,
                               rtol=1e-5)


def test_packed_tokens_give_the_scene_tokens_of_the_padded_ones(monkeypatch):
    """Each row's valid tokens moved first and the padding cut (one car with many agents,
    another with many map pieces): the same scene tokens up to rounding."""
    import kigras_sumo.model as model_module

    torch.manual_seed(0)
    model = KigrasModel(ModelConfig()).eval()
    b = random_batch(6, 1, seed=4, ka=9, m=11)
    b.agent_mask[:3, :, 3:] = False  # three cars with few agents, three with few pieces
    b.map_mask[3:, :, 4:] = False
    x = torch.randn(6, 21, 64)
    mask = torch.cat([torch.ones(6, 1, dtype=torch.bool), b.agent_mask[:, 0],
                      b.map_mask[:, 0]], 1)
    packed, packed_mask = model_module._packed(x, mask)
    assert packed.shape[1] < 21 and torch.equal(packed[:, 0], x[:, 0])
    assert torch.equal(packed_mask.sum(1), mask.sum(1))
    with torch.inference_mode():
        got = model.fuse(b)
        monkeypatch.setattr(model_module, "_packed", lambda x, mask: (x, mask))
        padded = model.fuse(b)
    torch.testing.assert_close(got, padded, atol=1e-5, rtol=1e-5)


def test_chunked_inference_encoding_equals_one_pass():
    torch.manual_seed(0)
    model = KigrasModel(ModelConfig(d_model=16, heads=2, fusion_layers=2, temporal_layers=1))
    model.INFERENCE_CHUNK = 3
    b = random_batch(7, 1)
    threads = torch.get_num_threads()
    with torch.no_grad():
        whole = model.fuse(b)
        for workers in (1, 2):  # in turn, and side by side on two threads
            torch.set_num_threads(workers)
            chunked = model.encode(b)
            assert torch.get_num_threads() == workers  # restored after the threads' ones
            torch.testing.assert_close(chunked, whole, atol=1e-6, rtol=1e-6)
        chunks, join = model.encode_chunks(b, 2)  # the controller's way, beside its guard
        assert len(chunks) == 3
        parts, _ = beside_map(model.fuse, chunks, lambda: None)
        torch.testing.assert_close(join(parts), whole, atol=1e-6, rtol=1e-6)
    torch.set_num_threads(threads)


def test_padding_slots_nobody_uses_are_trimmed_without_changing_the_scene_tokens(
        monkeypatch):
    torch.manual_seed(0)
    model = KigrasModel(ModelConfig(d_model=16, heads=2, fusion_layers=2, temporal_layers=1))
    b = random_batch(4, 2, ka=9, m=11)
    pad = dict(b.__dict__)
    pad["agent_mask"] = b.agent_mask.clone()
    pad["agent_mask"][..., 6:] = False  # slots 6 … 8 empty in every sequence …
    pad["agent_mask"][..., 0] = True
    pad["map_mask"] = b.map_mask.clone()
    pad["map_mask"][..., 8:] = False  # … and map slots 8 … 10
    padded = StepBatch(**pad)
    small = padded.trimmed()
    assert small.agent_mask.shape[-1] <= 6 and small.map_mask.shape[-1] <= 8
    with torch.no_grad():
        trimmed = model.fuse(padded)
        monkeypatch.setattr(StepBatch, "trimmed", lambda self: self)
        full = model.fuse(padded)
    torch.testing.assert_close(trimmed, full, atol=1e-5, rtol=1e-5)


def test_the_vector_encoders_one_product_equals_relu_masking_and_pooling():
    """The padding flag and the bias ride in the per-vector product (model.VectorEncoder):
    the same embeddings and gradients as the plain relu → zero the padding → max-pool."""
    from kigras_sumo.model import VectorEncoder

    torch.manual_seed(0)
    enc = VectorEncoder(16)
    vec = (torch.randn(6, 5, 8, 4) * 30.0).requires_grad_()
    mask = torch.rand(6, 5, 8) > 0.4
    mask[0, 0] = False  # an element without vectors pools to zeros
    delta = vec[..., 2:] - vec[..., :2]
    length = delta.norm(dim=-1, keepdim=True)
    feats = torch.cat([vec, delta / length.clamp_min(1e-3), length], dim=-1)
    h = torch.relu(enc.point(feats)).masked_fill(~mask[..., None], 0.0)
    reference = enc.mlp(h.amax(dim=-2))
    got = enc(vec, mask)
    torch.testing.assert_close(got, reference, atol=1e-5, rtol=1e-5)
    g_ref = torch.autograd.grad(reference.sum(), [vec, enc.point.weight, enc.point.bias])
    g_got = torch.autograd.grad(got.sum(), [vec, enc.point.weight, enc.point.bias])
    for a, b in zip(g_got, g_ref, strict=True):
        torch.testing.assert_close(a, b, atol=1e-4, rtol=1e-4)
