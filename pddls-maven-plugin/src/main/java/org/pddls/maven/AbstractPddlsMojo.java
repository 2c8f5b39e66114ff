package org.pddls.maven;

import java.io.File;
import java.util.ArrayList;
import java.util.List;
import org.apache.maven.plugin.AbstractMojo;
import org.apache.maven.plugin.MojoExecutionException;
import org.apache.maven.plugin.MojoFailureException;
import org.apache.maven.plugins.annotations.Parameter;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.Severity;

/** What every goal shares: {@code <skip>} / {@code -Dpddls.skip}, the project's folders, the scenarios. */
abstract class AbstractPddlsMojo extends AbstractMojo {

  /** Skips the goal ({@code -Dpddls.skip=true}). */
  @Parameter(property = "pddls.skip", defaultValue = "false")
  protected boolean skip;

  @Parameter(defaultValue = "${project.basedir}", readonly = true, required = true)
  protected File basedir;

  @Parameter(defaultValue = "${project.build.directory}", readonly = true, required = true)
  protected File buildDirectory;

  /** The scenarios of {@code plan} and {@code resolve}. */
  @Parameter
  protected List<Scenario> scenarios = new ArrayList<>();

  @Override
  public final void execute() throws MojoExecutionException, MojoFailureException {
    if (skip) {
      getLog().info("pddls: skipped");
      return;
    }
    run();
  }

  protected abstract void run() throws MojoExecutionException, MojoFailureException;

  /** A diagnostic on one line as {@code pddls} prints it, {@code FILE:LINE:COL: error: ... [code]}, for IDEs. */
  protected void print(Diagnostic d) {
    if (d.severity() == Severity.WARNING) {
      getLog().warn(d.format());
    } else {
      getLog().error(d.format());
    }
  }

  protected List<Scenario> scenarios() {
    return scenarios == null ? List.of() : scenarios;
  }
}
