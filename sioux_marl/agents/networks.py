"""The per-agent policy and value networks of §4.2.2, batched over agents.

Each agent i has a policy net and a value net (no shared layers): one ReLU FC layer per state type
(SA: wave 140, wait 60, arrival 50, fingerprint 70; RA: arrival 20, down 70, wave 200, fingerprint
50 — the paper's FC1-FC4), their outputs concatenated into an LSTM of 128, then a softmax policy
head or a scalar value head. Another observation (``signal_observation``, ``route_observation``)
brings its own blocks (the env's ``observation_layout``): FC widths are taken in order, one per
block, so sumo-rl's four blocks use all four and a one-block observation the first.

Running 58 small nets one by one costs 58 Python calls per layer, so the nets of a tower (all policy
nets, or all value nets) are *stacked*: a layer holds ``(n_agents, in, out)`` weights applied with
one ``bmm``. Agents of a kind have different block sizes, so each block is zero-padded to the
largest size over that kind; padded inputs are zero and padded weight rows start (and, their
gradient being zero, stay) at zero, so the stack computes exactly what separate nets would.
Padded policy logits are masked to ``-inf``. The LSTM is written out (:class:`StackedLSTM`)
because ``nn.LSTM`` cannot hold per-agent weights; its hand-written backward computes the
recurrent weight gradient as one GEMM after the backward recursion instead of one per step.

Initialisation (the paper is silent): orthogonal per agent net, gain sqrt(2) for the ReLU FCs, 1 for
the LSTM, 0.01 for the policy head (near-uniform first policies) and 1 for the value head; biases 0.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Mapping, Sequence

import torch
from torch import Tensor, nn

from sioux_marl.agents.inputs import KindLayout
from sioux_marl.errors import ConfigError

State = tuple[Tensor, Tensor]  # LSTM (h, c), each (n_agents, n_envs, lstm_size)


def autocast(device: torch.device, bfloat16: bool) -> contextlib.AbstractContextManager:
    """bfloat16 autocast on ``device`` (CPU or CUDA), or autocast off. Devices without autocast
    (e.g. ``meta``, which tests use to check device placement) run as they are, in float32."""
    if torch.amp.is_autocast_available(device.type):
        return torch.autocast(device.type, dtype=torch.bfloat16, enabled=bfloat16)
    if bfloat16:
        raise ValueError(f"bfloat16 mixed precision needs autocast, which torch has not for device {device}")
    return contextlib.nullcontext()


class StackedLinear(nn.Module):
    """``n`` independent affine maps, ``y[i] = x[i] @ weight[i] + bias[i]``, as one ``baddbmm``."""

    def __init__(self, n: int, d_in: int, d_out: int, bias: bool = True):
        super().__init__()
        self.weight = nn.Parameter(torch.zeros(n, d_in, d_out))
        self.bias = nn.Parameter(torch.zeros(n, d_out)) if bias else None

    def init_(self, in_sizes: Sequence[int], out_sizes: Sequence[int], gain: float) -> None:
        """Orthogonal init of each net's actual (in, out) block, as that net alone would get; pads stay 0."""
        with torch.no_grad():
            self.weight.zero_()
            for i, (d_in, d_out) in enumerate(zip(in_sizes, out_sizes)):
                if d_in and d_out:
                    nn.init.orthogonal_(self.weight[i, :d_in, :d_out], gain)
            if self.bias is not None:
                self.bias.zero_()


def affine(x: Tensor, weight: Tensor, bias: Tensor | None) -> Tensor:
    """x (n, rows, in) -> (n, rows, out) with each net's own weights."""
    return torch.bmm(x, weight) if bias is None else torch.baddbmm(bias.unsqueeze(1), x, weight)


class StackedLSTM(torch.autograd.Function):
    """LSTM over a sequence for ``n`` nets at once; gates in ``nn.LSTMCell`` order (i, f, g, o).

    Input: gate pre-activations from the inputs ``gx`` (n, T, E, 4L) (the input projection is a plain
    batched GEMM over all T), recurrent weights ``w_hh`` (n, L, 4L), initial ``h0``, ``c0`` (n, E, L).
    Output: hidden states (n, T, E, L) and the final (h, c).
    """

    @staticmethod
    def forward(ctx, gx: Tensor, w_hh: Tensor, h0: Tensor, c0: Tensor):  # type: ignore[override]
        with autocast(gx.device, bfloat16=False):  # the recurrence stays float32 under autocast
            return StackedLSTM._forward(ctx, gx, w_hh, h0, c0)

    @staticmethod
    def _forward(ctx, gx: Tensor, w_hh: Tensor, h0: Tensor, c0: Tensor):
        n, steps, n_envs, four = gx.shape
        size = four // 4
        ctx.gx_dtype = gx.dtype
        # Time-first float32 buffers, so each step's slices are contiguous; gx (maybe bfloat16) is
        # read one step at a time, never transposed or cast as a whole.
        gates = h0.new_empty(steps, n, n_envs, four)
        hs = h0.new_empty(steps + 1, n, n_envs, size)
        cs = h0.new_empty(steps + 1, n, n_envs, size)
        hs[0], cs[0] = h0, c0
        for t in range(steps):
            g = gates[t]
            g.copy_(gx[:, t]).baddbmm_(hs[t], w_hh)
            g[..., : 2 * size].sigmoid_()
            g[..., 2 * size : 3 * size].tanh_()
            g[..., 3 * size :].sigmoid_()
            i, f, gg, o = g.chunk(4, dim=-1)
            torch.addcmul(f * cs[t], i, gg, out=cs[t + 1])
            torch.mul(o, torch.tanh(cs[t + 1]), out=hs[t + 1])
        ctx.save_for_backward(gates, hs, cs, w_hh)
        return hs[1:].transpose(0, 1).contiguous(), hs[-1].clone(), cs[-1].clone()

    @staticmethod
    def backward(ctx, d_out: Tensor, d_h: Tensor, d_c: Tensor):  # type: ignore[override]
        with autocast(d_out.device, bfloat16=False):
            return StackedLSTM._backward(ctx, d_out, d_h, d_c)

    @staticmethod
    def _backward(ctx, d_out: Tensor, d_h: Tensor, d_c: Tensor):
        gates, hs, cs, w_hh = ctx.saved_tensors
        steps, n, n_envs, four = gates.shape
        d_gates = gates.new_empty(n, steps, n_envs, four)  # laid out as gx: no transposed copy upstream
        w_t = w_hh.transpose(1, 2).contiguous()  # once: bmm would copy the transposed view at every step
        for t in reversed(range(steps)):
            d_h = d_h + d_out[:, t]
            i, f, g, o = gates[t].chunk(4, dim=-1)
            tanh_c = torch.tanh(cs[t + 1])
            d_c = d_c + d_h * o * (1 - tanh_c * tanh_c)
            dg_t = d_gates[:, t]
            di, df, dg, do = dg_t.chunk(4, dim=-1)
            torch.mul(d_c * g, i * (1 - i), out=di)
            torch.mul(d_c * cs[t], f * (1 - f), out=df)
            torch.mul(d_c * i, 1 - g * g, out=dg)
            torch.mul(d_h * tanh_c, o * (1 - o), out=do)
            d_c = d_c * f
            d_h = torch.bmm(dg_t, w_t)
        # One GEMM over all steps, sum_t h_{t-1}^T dgates_t, instead of one per step.
        h_prev = hs[:steps].transpose(0, 1).reshape(n, steps * n_envs, -1)
        d_w = torch.bmm(h_prev.transpose(1, 2), d_gates.reshape(n, steps * n_envs, four))
        return d_gates.to(ctx.gx_dtype), d_w, d_h, d_c


class Tower(nn.Module):
    """All agents' policy nets, or all their value nets, stacked (agent order of the env)."""

    def __init__(
        self,
        layouts: Sequence[KindLayout],
        hidden: Mapping[str, Sequence[int]],
        lstm_size: int,
        out_sizes: Sequence[int],
        head_gain: float,
    ):
        super().__init__()
        self.fc = nn.ModuleDict()
        self.ih = nn.ModuleDict()
        for lay in layouts:
            if len(lay.pads) > len(hidden[lay.kind]):
                raise ConfigError(
                    f"{lay.kind}_hidden", tuple(hidden[lay.kind]),
                    f"a width for each of the {len(lay.pads)} blocks of the {lay.kind} agents' observation {list(lay.blocks)}",
                )  # fmt: skip
            widths = tuple(hidden[lay.kind])[: len(lay.pads)]  # an observation of fewer blocks uses the first widths
            n = len(lay.agents)
            self.fc[lay.kind] = nn.ModuleList(StackedLinear(n, p, w) for p, w in zip(lay.pads, widths))
            for j, layer in enumerate(self.fc[lay.kind]):
                layer.init_([s[j] for s in lay.sizes], [widths[j]] * n, math.sqrt(2))
            self.ih[lay.kind] = StackedLinear(n, sum(widths), 4 * lstm_size)
            self.ih[lay.kind].init_([sum(widths)] * n, [4 * lstm_size] * n, 1.0)
        n_all = len(out_sizes)
        self.hh = StackedLinear(n_all, lstm_size, 4 * lstm_size, bias=False)
        self.hh.init_([lstm_size] * n_all, [4 * lstm_size] * n_all, 1.0)
        self.head = StackedLinear(n_all, lstm_size, max(out_sizes))
        self.head.init_([lstm_size] * n_all, out_sizes, head_gain)
        # The agent index of each net of a stacked parameter: buffers, so they move with .to(device)
        # (and, not persistent, stay out of checkpoints).
        self._kinds = [lay.kind for lay in layouts]
        for lay in layouts:
            self.register_buffer(f"ids_{lay.kind}", torch.tensor(lay.index), persistent=False)
        self.register_buffer("ids_all", torch.arange(n_all), persistent=False)

    def agent_params(self) -> list[tuple[nn.Parameter, Tensor]]:
        """Every parameter with the agent index of each slice along its first axis (for per-net clipping)."""
        out = []
        for kind in self._kinds:
            ids = getattr(self, f"ids_{kind}")
            for layer in (*self.fc[kind], self.ih[kind]):
                out += [(layer.weight, ids), (layer.bias, ids)]
        out += [(self.hh.weight, self.ids_all), (self.head.weight, self.ids_all), (self.head.bias, self.ids_all)]
        return out


def _stack(parts: Sequence[Tensor]) -> Tensor:
    return parts[0] if len(parts) == 1 else torch.cat(parts)


def run_towers(
    towers: Sequence[Tower], layouts: Sequence[KindLayout], xs: Mapping[str, Tensor], state: State, bfloat16: bool = False
) -> tuple[Tensor, State]:
    """LSTM outputs of several towers at once, stacked ``[tower 0 agents, tower 1 agents, ...]``.

    ``xs[kind]``: padded inputs (n_kind, T, E, width); ``state``: (h, c) stacked like the output.
    Returns hidden states (n_towers * n_agents, T, E, L) and the final state. ``bfloat16`` runs the
    FC layers and the LSTM input projection (the big GEMMs over all T) in bfloat16 with float32
    weights (autocast); the recurrence, heads and losses stay float32.
    """
    k = len(towers)
    gate_parts: dict[str, Tensor] = {}
    with autocast(state[0].device, bfloat16):
        for lay in layouts:
            gate_parts[lay.kind] = _input_gates(towers, lay, xs[lay.kind])
    # Reorder from per-kind stacks to tower-major agent order (kinds are contiguous in agent order).
    gx = _stack([gate_parts[lay.kind][i * len(lay.agents) : (i + 1) * len(lay.agents)] for i in range(k) for lay in layouts])
    out, h, c = StackedLSTM.apply(gx, _stack([t.hh.weight for t in towers]), *state)
    return out, (h, c)


def _input_gates(towers: Sequence[Tower], lay: KindLayout, x: Tensor) -> Tensor:
    """FC1-FC4 then the LSTM input projection of one agent kind, for every tower: (k * n, T, E, 4L)."""
    k = len(towers)
    n, steps, n_envs, _ = x.shape
    x = _stack([x.reshape(n, steps * n_envs, -1)] * k)
    feats, start = [], 0
    for j, pad in enumerate(lay.pads):
        w = _stack([t.fc[lay.kind][j].weight for t in towers])
        b = _stack([t.fc[lay.kind][j].bias for t in towers])
        feats.append(torch.relu(affine(x[..., start : start + pad], w, b)))  # pad 0: ReLU(bias), a zero input
        start += pad
    ih = [t.ih[lay.kind] for t in towers]
    gates = affine(torch.cat(feats, dim=-1), _stack([m.weight for m in ih]), _stack([m.bias for m in ih]))
    return gates.reshape(k * n, steps, n_envs, -1)


class ActorCritic(nn.Module):
    """Policy and value towers of every agent; the agents of ``layouts`` in the env's agent order."""

    def __init__(
        self, layouts: Sequence[KindLayout], n_actions: Sequence[int], hidden: Mapping[str, Sequence[int]], lstm_size: int = 128
    ):
        super().__init__()
        if [i for lay in layouts for i in lay.index] != list(range(len(n_actions))):
            raise ValueError("agents of a kind must be contiguous in the agent order (SAs, then RAs)")
        self.layouts = list(layouts)
        self.lstm_size = lstm_size
        self.n_agents = len(n_actions)
        self.policy = Tower(layouts, hidden, lstm_size, n_actions, head_gain=0.01)
        self.value = Tower(layouts, hidden, lstm_size, [1] * self.n_agents, head_gain=1.0)
        mask = torch.arange(max(n_actions)).unsqueeze(0) < torch.tensor(n_actions).unsqueeze(1)
        self.register_buffer("action_mask", mask, persistent=False)

    def zero_state(self, n_envs: int) -> State:
        z = torch.zeros(self.n_agents, n_envs, self.lstm_size, device=self.action_mask.device)
        return z, z.clone()

    def _logits(self, h: Tensor) -> Tensor:
        n, steps, n_envs, size = h.shape
        logits = affine(h.reshape(n, -1, size), self.policy.head.weight, self.policy.head.bias)
        return logits.reshape(n, steps, n_envs, -1).masked_fill(~self.action_mask[:, None, None, :], -math.inf)

    def _values(self, h: Tensor) -> Tensor:
        n, steps, n_envs, size = h.shape
        return affine(h.reshape(n, -1, size), self.value.head.weight, self.value.head.bias).reshape(n, steps, n_envs)

    def act(self, xs: Mapping[str, Tensor], state: State) -> tuple[Tensor, State]:
        """Policy nets only (acting needs no values): masked logits (n_agents, T, E, max_actions)."""
        h, state = run_towers([self.policy], self.layouts, xs, state)
        return self._logits(h), state

    def evaluate(self, xs: Mapping[str, Tensor], state: State) -> tuple[Tensor, State]:
        """Value nets only: values (n_agents, T, E)."""
        h, state = run_towers([self.value], self.layouts, xs, state)
        return self._values(h), state

    def forward(
        self, xs: Mapping[str, Tensor], policy_state: State, value_state: State, bfloat16: bool = False
    ) -> tuple[Tensor, Tensor, State, State]:
        """Both towers in one stack: logits, values and each tower's final state (``bfloat16``: see
        :func:`run_towers`)."""
        state = tuple(torch.cat(pair) for pair in zip(policy_state, value_state))
        h, (hn, cn) = run_towers([self.policy, self.value], self.layouts, xs, state, bfloat16)
        n = self.n_agents
        return self._logits(h[:n]), self._values(h[n:]), (hn[:n], cn[:n]), (hn[n:], cn[n:])
