package org.pddls.core.check;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.TypedName;

/** Checking is linear: a problem with a million init atoms checks in well under a second. */
@Tag("slow")
class CheckerScaleTest {

  @Test
  void checksAMillionInitAtomsQuickly() {
    Domain domain =
        Domain.builder("d")
            .requirement(":strips")
            .requirement(":typing")
            .type(TypedName.of("thing", "object"))
            .type(TypedName.of("Node", "thing"))
            .predicate(
                new PredicateDeclaration(
                    "link", List.of(TypedName.of("?a", "thing"), TypedName.of("?b", "thing")), SourceSpan.NONE))
            .build();
    Problem.Builder b = Problem.builder("large", "d");
    for (int i = 0; i < 1000; i++) {
      b.object(TypedName.of("o" + i, "node"));
    }
    List<InitElement> init = new ArrayList<>();
    for (int i = 0; i < 1_000_000; i++) {
      init.add(
          new Atom(
              "Link",
              List.of(ObjectName.of("o" + (i % 1000)), ObjectName.of("O" + (i / 1000 % 1000))),
              SourceSpan.NONE));
    }
    Problem problem = b.init(init).build();
    ModelChecker checker = ModelChecker.create(CheckSettings.STRICT);
    checker.check(problem, domain, ErrorHandler.silent()); // warm-up
    // CPU time of this thread: the build machine is shared, wall time would measure the neighbours.
    java.lang.management.ThreadMXBean cpu = java.lang.management.ManagementFactory.getThreadMXBean();
    long start = cpu.getCurrentThreadCpuTime();
    checker.check(problem, domain, ErrorHandler.silent());
    long millis = (cpu.getCurrentThreadCpuTime() - start) / 1_000_000;
    System.out.printf("checker: 1M init atoms in %d ms CPU%n", millis);
    assertTrue(millis < 1_000, "took " + millis + " ms");
  }
}
