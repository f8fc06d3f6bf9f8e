"""JSON Schema of a recording sidecar (format_version 1).

The same schema is published as ``docs/recording.schema.json``; a test asserts the two
are identical, so edit both (or regenerate the doc file with
``python -c "import json, machdyn.io._recording_schema as s; print(json.dumps(s.SCHEMA, indent=2))"``).
"""
from __future__ import annotations

FORMAT_VERSION = 1

_NUMBER_WITH_UNIT = {
    "type": "object",
    "required": ["value", "unit"],
    "additionalProperties": False,
    "properties": {
        "value": {"type": "number"},
        "unit": {"type": "string"},
    },
}

SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "$id": "https://machdyn.invalid/recording.schema.json",
    "title": "machdyn recording sidecar",
    "description": "Describes the channels, units, sample rate, speed and origin of one "
                   "recording file (.csv, .npz, .mat or .wav). See docs/recording-format.md.",
    "type": "object",
    "required": ["format_version", "sample_rate_hz", "synthetic", "source", "channels"],
    "additionalProperties": False,
    "properties": {
        "format_version": {"const": FORMAT_VERSION},
        "sample_rate_hz": {"type": "number", "exclusiveMinimum": 0},
        "synthetic": {"type": "boolean",
                      "description": "true for virtual-bench / simulated output, false for "
                                     "measured data"},
        "source": {"type": "string", "minLength": 1},
        "speed": {
            "description": "Constant shaft/cam speed: a number, or a scalar variable of a "
                           ".mat/.npz file",
            "oneOf": [
                _NUMBER_WITH_UNIT,
                {
                    "type": "object",
                    "required": ["from_variable", "unit"],
                    "additionalProperties": False,
                    "properties": {
                        "from_variable": {"type": "string", "minLength": 1},
                        "unit": {"type": "string"},
                    },
                },
            ],
        },
        "tach_channel": {"type": ["string", "null"]},
        "time_column": {"type": ["string", "null"]},
        "notes": {"type": "string"},
        "channels": {
            "type": "object",
            "minProperties": 1,
            "propertyNames": {"pattern": "^[A-Za-z_][A-Za-z0-9_.-]*$"},
            "additionalProperties": {
                "type": "object",
                "required": ["quantity", "unit"],
                "additionalProperties": False,
                "properties": {
                    "quantity": {"type": "string", "minLength": 1},
                    "unit": {"type": "string"},
                    "dof": {"type": ["string", "null"]},
                    "role": {"enum": ["measure", "drive", "tach"]},
                    "variable": {"type": "string", "minLength": 1},
                    "sensitivity": _NUMBER_WITH_UNIT,
                    "description": {"type": "string"},
                },
            },
        },
    },
}
