package org.pddls.planner.external;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.planner.Planner;
import org.pddls.planner.PlanningException;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.external.internal.ExternalRun;
import org.pddls.planner.external.internal.Installation;
import org.pddls.planner.external.internal.Memo;
import org.pddls.planner.external.internal.PythonPackages;

/**
 * What Fast Downward's and ENHSP's adapters share: their {@link ExternalSettings}, and the program
 * located once per instance, in this order: the explicit path, an environment variable, what pip
 * installed (a file inside a Python package, found by asking the interpreter).
 */
abstract class InstalledPlanner implements Planner {

  final ExternalSettings settings;
  private final String variable;
  private final Memo<Optional<Installation>> installation;

  /**
   * @param variable the environment variable naming the program
   * @param module the Python package pip installs it in
   * @param inside the program's path inside that package
   */
  InstalledPlanner(ExternalSettings settings, String variable, String module, String... inside) {
    this.settings = settings;
    this.variable = variable;
    this.installation = new Memo<>(() -> Installation.locate(settings.program(), variable,
        () -> PythonPackages.packageDirectory(PythonPackages.interpreter(settings.python()), module)
            .map(directory -> directory.resolve(Path.of("", inside)))));
  }

  public ExternalSettings settings() {
    return settings;
  }

  /** The explicit Python interpreter, if one was set. */
  public Optional<Path> python() {
    return settings.pythonPath();
  }

  public List<String> extraArguments() {
    return settings.extraArguments();
  }

  public Duration timeout() {
    return settings.timeout();
  }

  /**
   * The program this planner would run, or empty when it is not installed.
   *
   * @throws PlanningException when the explicit path or the environment variable names a missing file
   */
  public Optional<Path> locate() {
    return installation.get().map(Installation::path);
  }

  /** The located program, or a PlanningException saying how to install it. */
  final Path located(String program, String module, String installHint) {
    String interpreter = PythonPackages.interpreter(settings.python());
    return locate().orElseThrow(() -> new PlanningException(program + " is not installed (" + interpreter
        + " found no " + module + "; " + PythonPackages.PYTHON_VARIABLE + " selects another Python): "
        + installHint));
  }

  final PlanningResult run(ExternalRun.Adapter adapter, Domain domain, Problem problem) {
    return ExternalRun.run(adapter, domain, problem, settings.timeout(), settings.temporaryDirectory(),
        settings.maxOutputBytes());
  }

  String variable() {
    return variable;
  }
}
