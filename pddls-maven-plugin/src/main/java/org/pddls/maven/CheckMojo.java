package org.pddls.maven;

import java.io.File;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.stream.Stream;
import org.apache.maven.plugin.MojoFailureException;
import org.apache.maven.plugins.annotations.LifecyclePhase;
import org.apache.maven.plugins.annotations.Mojo;
import org.apache.maven.plugins.annotations.Parameter;
import org.pddls.core.check.CheckSettings;
import org.pddls.core.check.ModelChecker;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.diag.Severity;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.ParserSettings;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.context.ContextResolver;

/**
 * {@code pddls:check}: every {@code .pddls} and {@code .pddl} file under the sources, checked as {@code pddls
 * check} checks them (each problem against the domain its {@code :domain} names, contexts given their
 * JSON-LD meaning). Any error fails the build; each is printed {@code FILE:LINE:COL: error: ... [code]}.
 */
@Mojo(name = "check", defaultPhase = LifecyclePhase.VERIFY, threadSafe = true)
public class CheckMojo extends AbstractPddlsMojo {

  /** Folders (searched recursively) or files; default {@code src/main/pddls} and {@code src/test/pddls}. */
  @Parameter
  protected List<File> sources;

  /** Rejects the quirks of published benchmarks instead of warning ({@code pddls check --strict}). */
  @Parameter(property = "pddls.strict", defaultValue = "false")
  protected boolean strict;

  @Override
  protected void run() throws MojoFailureException {
    List<Path> files = files();
    PddlParser parser = PddlParser.create(ParserSettings.DEFAULT.toBuilder().strict(strict).build());
    ModelChecker checker = ModelChecker.create(strict ? CheckSettings.STRICT : CheckSettings.LENIENT);
    ContextResolver contexts = ContextResolver.create();
    Set<Diagnostic> found = new LinkedHashSet<>();
    ErrorHandler collect = found::add;
    Map<Path, PddlDocument> parsed = new LinkedHashMap<>();
    for (Path f : files) {
      try {
        parsed.put(f, parser.parse(f, collect));
      } catch (InputException e) {
        found.addAll(e.diagnostics());
      }
    }
    Map<String, Domain> domains = new LinkedHashMap<>();
    parsed.values().forEach(d -> {
      if (d instanceof Domain domain) {
        domains.putIfAbsent(domain.name().toLowerCase(Locale.ROOT), domain);
      }
    });
    for (PddlDocument doc : parsed.values()) {
      try {
        if (doc instanceof Domain d) {
          checker.check(d, collect);
          if (d.context() != null) {
            contexts.resolve(d, collect);
          }
        } else if (doc instanceof Problem p) {
          Domain d = domains.get(p.domain().toLowerCase(Locale.ROOT));
          if (d == null) {
            collect.report(Diagnostic.warning(p.span(), "domain-not-given", "domain '" + p.domain()
                + "' of problem '" + p.name() + "' is not among the files checked: domain-dependent checks skipped",
                "put its domain under the sources too"));
          } else {
            checker.check(p, d, collect);
            if (p.context() != null) {
              contexts.resolve(p, d, collect);
            }
          }
        }
      } catch (InputException e) {
        found.addAll(e.diagnostics());
      }
    }
    found.forEach(this::print);
    long errors = found.stream().filter(d -> d.severity() != Severity.WARNING).count();
    getLog().info(String.format(Locale.ROOT, "pddls check: %d file%s, %d error%s, %d warning%s", files.size(),
        files.size() == 1 ? "" : "s", errors, errors == 1 ? "" : "s", found.size() - errors,
        found.size() - errors == 1 ? "" : "s"));
    if (errors > 0) {
      throw new MojoFailureException("pddls check: " + errors + " error" + (errors == 1 ? "" : "s")
          + " in the PDDLS sources (listed above as FILE:LINE:COL)");
    }
  }

  private List<Path> files() {
    List<File> roots = sources != null && !sources.isEmpty() ? sources
        : List.of(new File(basedir, "src/main/pddls"), new File(basedir, "src/test/pddls"));
    List<Path> out = new ArrayList<>();
    for (File r : roots) {
      Path root = (r.isAbsolute() ? r : new File(basedir, r.getPath())).toPath();
      if (Files.isRegularFile(root)) {
        out.add(root);
      } else if (Files.isDirectory(root)) {
        try (Stream<Path> walk = Files.walk(root)) {
          walk.filter(Files::isRegularFile)
              .filter(p -> p.toString().endsWith(".pddls") || p.toString().endsWith(".pddl"))
              .sorted().forEach(out::add);
        } catch (IOException e) {
          throw new UncheckedIOException(e);
        }
      }
    }
    return out;
  }
}
