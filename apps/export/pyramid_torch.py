"""PyTorch modules of a MotionPyramid export (`mpyr export pyramid --format torch`).

The export directory holds one state dict per network (level<l>_<kind>.pt, read with torch.load)
and manifest.json, which gives each network's kind, layer sizes, activations, normaliser clip,
log-variance clamp and phases. load_network builds the module and loads its weights:

    import pyramid_torch
    encoder = pyramid_torch.load_network(directory, "level1_encoder")
    mean, log_std = encoder(proprio, goal)          # raw observation columns in
    decoder = pyramid_torch.load_network(directory, "level2_decoder")
    child = decoder(latent, proprio, phase)         # phase: int64 [batch] in [0, phases)

Every module takes raw inputs and computes what mpyr's C++ code computes (docs/export.md):
  normaliser  clamp(x * scale + shift, -clip, clip), scale = 1 / sqrt(var + eps),
              shift = -mean * scale (the encoder's over [proprio, goal], the others' over proprio)
  encoder     heads = MLP(normaliser([proprio, goal])), [batch, 2 latent_dim]
  prior       heads = MLP(normaliser(proprio))
              mean = heads[:, :d], log_std = 0.5 * clamp(heads[:, d:], logvar_min, logvar_max)
  decoder     MLP([latent, normaliser(proprio), one_hot(phase, phases)]) (no phase at level 1)
  MLP         Linear layers, the hidden activation after each but the last, the output
              activation after the last
"""

import json
import os

import torch
from torch import nn
from torch.nn import functional as F

ACTIVATIONS = {
    "identity": lambda x: x,
    "relu": F.relu,
    "silu": F.silu,
    "elu": F.elu,
    "tanh": torch.tanh,
}


class Normalizer(nn.Module):
    """clamp(x * scale + shift, -clip, clip) with the exported scale and shift buffers."""

    def __init__(self, dim, clip):
        super().__init__()
        self.clip = float(clip)
        self.register_buffer("scale", torch.ones(dim))
        self.register_buffer("shift", torch.zeros(dim))

    def forward(self, x):
        return torch.clamp(x * self.scale + self.shift, -self.clip, self.clip)


class Mlp(nn.Module):
    """Linear layers of `sizes`; `hidden` after every layer but the last, `output` after it."""

    def __init__(self, sizes, hidden, output):
        super().__init__()
        self.layers = nn.ModuleList(nn.Linear(a, b) for a, b in zip(sizes[:-1], sizes[1:]))
        self.hidden = ACTIVATIONS[hidden]
        self.output = ACTIVATIONS[output]

    def forward(self, x):
        last = len(self.layers) - 1
        for index, layer in enumerate(self.layers):
            x = layer(x)
            x = self.output(x) if index == last else self.hidden(x)
        return x


class _GaussianNetwork(nn.Module):
    """The encoder's and prior's shared part: normaliser, MLP, Gaussian head."""

    def __init__(self, config):
        super().__init__()
        self.normalizer = Normalizer(config["layers"][0], config["obs_clip"])
        self.mlp = Mlp(config["layers"], config["hidden_activation"], config["output_activation"])
        self.latent_dim = config["latent_dim"]
        self.logvar_min = float(config["logvar_min"])
        self.logvar_max = float(config["logvar_max"])

    def _head(self, x):
        heads = self.mlp(self.normalizer(x))
        d = self.latent_dim
        log_variance = torch.clamp(heads[:, d:], self.logvar_min, self.logvar_max)
        return heads[:, :d], 0.5 * log_variance


class Encoder(_GaussianNetwork):
    """q_l(z | s^p, goal): (proprio [B, P], goal [B, G]) -> (mean [B, d], log_std [B, d])."""

    def forward(self, proprio, goal):
        return self._head(torch.cat([proprio, goal], dim=1))


class Prior(_GaussianNetwork):
    """p_l(z | s^p): proprio [B, P] -> (mean [B, d], log_std [B, d])."""

    def forward(self, proprio):
        return self._head(proprio)


class Decoder(nn.Module):
    """D_l(z, s^p[, phase]): (latent [B, d], proprio [B, P][, phase int64 [B]]) -> [B, output]."""

    def __init__(self, config):
        super().__init__()
        self.phases = config["phases"]
        self.normalizer = Normalizer(config["proprio_dim"], config["obs_clip"])
        self.mlp = Mlp(config["layers"], config["hidden_activation"], config["output_activation"])

    def forward(self, latent, proprio, phase=None):
        parts = [latent, self.normalizer(proprio)]
        if self.phases > 0:
            if phase is None:
                raise ValueError("this decoder takes a phase in [0, %d)" % self.phases)
            parts.append(F.one_hot(phase.long(), self.phases).to(latent.dtype))
        return self.mlp(torch.cat(parts, dim=1))


KINDS = {"encoder": Encoder, "prior": Prior, "decoder": Decoder}


def read_manifest(directory):
    with open(os.path.join(directory, "manifest.json"), encoding="utf-8") as f:
        return json.load(f)


def _load_state_dict(path):
    try:  # only tensors in the file: the restricted unpickler reads it where torch has one
        return torch.load(path, map_location="cpu", weights_only=True)
    except TypeError:  # torch before 1.13
        return torch.load(path, map_location="cpu")


def load_network(directory, name, manifest=None):
    """The network `name` (e.g. "level1_encoder") of an export directory, in eval mode."""
    manifest = manifest or read_manifest(directory)
    config = manifest["networks"][name]
    module = KINDS[config["kind"]](config)
    module.load_state_dict(_load_state_dict(os.path.join(directory, config["files"]["torch"])))
    return module.eval()


def load_pyramid(directory):
    """Every network of an export directory by name."""
    manifest = read_manifest(directory)
    return {name: load_network(directory, name, manifest) for name in manifest["networks"]}
