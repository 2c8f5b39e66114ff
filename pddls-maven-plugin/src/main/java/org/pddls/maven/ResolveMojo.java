package org.pddls.maven;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.apache.maven.plugin.MojoExecutionException;
import org.apache.maven.plugin.MojoFailureException;
import org.apache.maven.plugins.annotations.LifecyclePhase;
import org.apache.maven.plugins.annotations.Mojo;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.ResolutionReport;
import org.pddls.resolver.ResolvedProblemWriter;

/**
 * {@code pddls:resolve}: each scenario's resolved plain PDDL and report, as {@code pddls resolve --out}
 * writes them, under {@code target/pddls/NAME/}: {@code domain.pddl}, {@code problem.pddl}, {@code
 * resolution.jsonld}. All three are computed before any is written, and each replaces its old version in
 * one move. Default phase {@code process-test-resources}, so that tests can read them.
 */
@Mojo(name = "resolve", defaultPhase = LifecyclePhase.PROCESS_TEST_RESOURCES, threadSafe = true)
public class ResolveMojo extends AbstractPddlsMojo {

  @Override
  protected void run() throws MojoExecutionException, MojoFailureException {
    Inputs inputs = new Inputs(basedir);
    List<String> failures = new ArrayList<>();
    for (Scenario s : scenarios()) {
      try {
        Resolution r = inputs.resolve(s, this::print);
        Path dir = buildDirectory.toPath().resolve("pddls").resolve(s.name());
        write(dir, r);
        getLog().info("pddls resolve: scenario " + s.name() + ": " + r.addedFacts().size() + " facts added, written to "
            + dir);
      } catch (Inputs.Failed e) {
        e.diagnostics.forEach(this::print);
        failures.add("scenario " + s.name() + ": the inputs have errors: " + e.getMessage());
      } catch (IOException e) {
        throw new MojoExecutionException("cannot write the resolution of scenario " + s.name() + ": " + e.getMessage(), e);
      }
    }
    if (!failures.isEmpty()) {
      throw new MojoFailureException(String.join("\n", failures));
    }
  }

  /** Each file written beside its place, then moved in: a reader never sees half a file. */
  private static void write(Path dir, Resolution r) throws IOException {
    Map<String, String> files = new LinkedHashMap<>();
    StringWriter domain = new StringWriter();
    PddlWriter.create(WriterSettings.PLAIN_PDDL).write(r.domain(), domain);
    files.put("domain.pddl", domain.toString());
    StringWriter problem = new StringWriter();
    ResolvedProblemWriter.create().write(r, problem);
    files.put("problem.pddl", problem.toString());
    StringWriter report = new StringWriter();
    ResolutionReport.of(r).writeJsonLd(report);
    files.put("resolution.jsonld", report.toString());
    Files.createDirectories(dir);
    for (Map.Entry<String, String> f : files.entrySet()) {
      Path tmp = Files.createTempFile(dir, "." + f.getKey(), ".tmp");
      Files.writeString(tmp, f.getValue(), StandardCharsets.UTF_8);
      Files.move(tmp, dir.resolve(f.getKey()), StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
    }
  }
}
