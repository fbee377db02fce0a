"""The ``naowbc`` command line (DESIGN.md section 1). Parse, delegate, report.

Adding a command: decorate a function with ``@main.command()``; raise a
:class:`naowbc.errors.NaowbcError` subclass for anything the user must fix. The group
turns it into one ``error: ...`` line on stderr and the error's exit code (2 bad input,
3 diverged, 1 otherwise); ``--debug`` adds the traceback.
"""

from __future__ import annotations

import dataclasses
import json
import sys
import traceback
from typing import Any

import click

from naowbc import __version__
from naowbc.errors import NaowbcError, ScenarioError

__all__ = ["main"]


@dataclasses.dataclass(frozen=True)
class CliState:
    """Global options, in ``ctx.obj`` for every command."""

    debug: bool = False


def _print_error(message: str) -> None:
    click.echo(f"error: {message}", err=True)


class NaowbcGroup(click.Group):
    """A click group that reports naowbc errors as one line and an exit code."""

    def invoke(self, ctx: click.Context) -> Any:
        debug = bool(ctx.params.get("debug"))
        try:
            return super().invoke(ctx)
        except (click.exceptions.Exit, click.exceptions.Abort, click.ClickException):
            raise  # click's own exits and usage errors (exit 2) keep their behaviour
        except NaowbcError as exc:
            if debug:
                traceback.print_exc(file=sys.stderr)
            _print_error(str(exc))
            ctx.exit(exc.exit_code)
        except Exception as exc:  # the CLI's last line of defence
            if debug:
                traceback.print_exc(file=sys.stderr)
                _print_error(f"{type(exc).__name__}: {exc}")
            else:
                first = str(exc).splitlines()[0] if str(exc) else ""
                _print_error(f"{type(exc).__name__}: {first} (run with --debug for the traceback)")
            ctx.exit(1)


@click.group(cls=NaowbcGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.option("--debug", is_flag=True, help="Show tracebacks for errors.")
@click.version_option(__version__, prog_name="naowbc")
@click.pass_context
def main(ctx: click.Context, debug: bool) -> None:
    """Whole-body control experiments for the NAO humanoid.

    \b
    Examples:
      naowbc validate scenarios/*.yaml     check scenario files (exit 0 or 2)
      naowbc schema > scenario.schema.json JSON Schema for editor completion
      naowbc --debug validate my.yaml      same, with tracebacks on errors

    Exit codes: 0 ok, 2 bad input, 3 simulation diverged, 1 anything else.
    """
    ctx.obj = CliState(debug=debug)


@main.command(short_help="Check scenario files; exit 0 if all good, else 2.")
@click.argument(
    "scenarios", nargs=-1, required=True, type=click.Path(dir_okay=False, path_type=str)
)
def validate(scenarios: tuple[str, ...]) -> None:
    """Check scenario files (base and every variant) against the schema.

    Prints "ok  FILE (variants: ...)" per good file and the problems of each bad file
    (file, key path, bad value, what is allowed). Exit 0 if all are good, else 2.

    \b
    Examples:
      naowbc validate scenarios/balance_left.yaml
      naowbc validate scenarios/*.yaml
    """
    from naowbc.experiment.scenario import load_scenario_file

    bad = 0
    for file in scenarios:
        try:
            loaded = load_scenario_file(file)
        except ScenarioError as exc:
            bad += 1
            _print_error(str(exc))
            continue
        names = loaded.variant_names
        click.echo(f"ok  {file}" + (f" (variants: {', '.join(names)})" if names else ""))
    if len(scenarios) > 1 and bad:
        click.echo(f"{bad} of {len(scenarios)} files have problems", err=True)
    if bad:
        raise click.exceptions.Exit(ScenarioError.exit_code)


@main.command(short_help="Print the scenario JSON Schema.")
def schema() -> None:
    """Print the JSON Schema of scenario files (for editors' YAML completion).

    \b
    Example:
      naowbc schema > scenario.schema.json
      # then, first line of a scenario, for the YAML language server:
      # yaml-language-server: $schema=scenario.schema.json
    """
    from naowbc.experiment.scenario import scenario_json_schema

    click.echo(json.dumps(scenario_json_schema(), indent=2))


if __name__ == "__main__":  # pragma: no cover
    main()


@main.command(short_help="Time one controller tick, split by component.")
@click.option("--repeats", default=2000, show_default=True, help="Ticks timed per case.")
@click.option("--json", "as_json", is_flag=True, help="Print the figures as one JSON object.")
def bench(repeats: int, as_json: bool) -> None:
    """Benchmark one WBOSC tick (com_height > capture_point > cam > posture) on the reduced
    model in single and double support: median and p99 in microseconds per component
    (robot_state = Pinocchio quantities, contact = constrained dynamics and Φ,
    tasks = task terms, wbosc = prioritized torque recursion, tick = all of it).

    \b
    Examples:
      naowbc bench
      naowbc bench --json | jq .tick_single_us_p50
    """
    from naowbc.bench import COMPONENTS, run_bench

    figures = run_bench(repeats)
    if as_json:
        click.echo(json.dumps(figures))
        return
    from rich.console import Console
    from rich.table import Table

    table = Table(title=f"WBOSC tick, reduced NAO (na = 22), {repeats} ticks per case, µs")
    table.add_column("component")
    for col in ("single p50", "single p99", "double p50", "double p99"):
        table.add_column(col, justify="right")
    for name in COMPONENTS:
        table.add_row(
            name,
            *(
                f"{figures[f'{name}_{sup}_us_{p}']:.1f}"
                for sup in ("single", "double")
                for p in ("p50", "p99")
            ),
        )
    Console().print(table)
