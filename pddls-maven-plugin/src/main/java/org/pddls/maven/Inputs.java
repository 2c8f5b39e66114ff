package org.pddls.maven;

import java.io.File;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.Resolver;

/**
 * Reads and resolves the scenarios of one goal's execution: one resolver per knowledge set (the ontology is
 * classified once however many scenarios share it), each used by one scenario at a time.
 */
final class Inputs {

  /** A scenario that could not be read or resolved: every diagnostic found, to print FILE:LINE:COL. */
  static final class Failed extends Exception {
    final List<Diagnostic> diagnostics;

    Failed(List<Diagnostic> diagnostics) {
      super(diagnostics.isEmpty() ? "failed" : diagnostics.get(0).format());
      this.diagnostics = diagnostics;
    }
  }

  private final Path basedir;
  private final Map<List<Path>, Resolver> resolvers = new ConcurrentHashMap<>();

  Inputs(File basedir) {
    this.basedir = basedir.toPath();
  }

  Path path(String relative) {
    return basedir.resolve(relative).normalize();
  }

  Resolution resolve(Scenario s, ErrorHandler warnings) throws Failed {
    Set<Diagnostic> seen = new LinkedHashSet<>();
    ErrorHandler collect = d -> {
      if (seen.add(d) && d.severity() == org.pddls.core.diag.Severity.WARNING) {
        warnings.report(d);
      }
    };
    try {
      if (s.problem() == null || s.domains().isEmpty()) {
        throw new Failed(List.of(Diagnostic.error(org.pddls.core.model.SourceSpan.NONE, "plugin-scenario",
            "scenario " + s.name() + " needs <domains><domain>...</domain></domains> and <problem>",
            "see the plugin's README")));
      }
      PddlParser parser = PddlParser.create();
      List<Domain> domains = new ArrayList<>();
      for (String d : s.domains()) {
        domains.add(parser.parseDomain(path(d), collect));
      }
      Problem problem = parser.parseProblem(path(s.problem()), collect);
      List<Path> kb = s.knowledge().stream().map(this::path).toList();
      Resolver resolver = resolvers.computeIfAbsent(kb, k -> Resolver.builder()
          .knowledge(KnowledgeBase.builder().addAll(k).build(collect)).build(collect));
      synchronized (resolver) {
        return resolver.resolve(domains, problem, collect);
      }
    } catch (InputException e) {
      seen.addAll(e.diagnostics());
      throw new Failed(seen.stream().filter(d -> d.severity() != org.pddls.core.diag.Severity.WARNING).toList());
    }
  }
}
