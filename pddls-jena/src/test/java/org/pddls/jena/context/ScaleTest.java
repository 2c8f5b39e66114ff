package org.pddls.jena.context;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Context;
import org.pddls.core.model.ContextEntry;
import org.pddls.core.model.IriRef;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.TermMapping;
import org.pddls.core.model.TypedName;

/**
 * Objects by the hundred thousand, bound IBM's way (one term each) and by a prefix: prints the time
 * per size so that a reader sees it grows about linearly. No timing assertion (see pddls-bench).
 */
@Tag("slow")
class ScaleTest {

  @Test
  void objectNamesResolveInAboutLinearTime() {
    ContextResolver resolver = ContextResolver.create();
    resolve(resolver, 2_000, true); // warm-up
    for (int n : new int[] {25_000, 50_000, 100_000}) {
      for (boolean termEach : new boolean[] {true, false}) {
        long t0 = System.nanoTime();
        LinkedNames names = resolve(resolver, n, termEach);
        long ms = (System.nanoTime() - t0) / 1_000_000;
        System.out.printf(
            "context scale: %,7d objects, %-14s %,6d ms, %5.1f us/object%n",
            n, termEach ? "term each:" : "one prefix:", ms, ms * 1000.0 / n);
        long objects = names.bindings().keySet().stream().filter(k -> k.kind() == SymbolKind.OBJECT).count();
        assertEquals(n, objects);
        assertEquals(
            Optional.of("http://example.org/o/obj" + (n - 1)), names.iriOf(SymbolKind.OBJECT, "obj" + (n - 1)));
      }
    }
  }

  private static LinkedNames resolve(ContextResolver resolver, int n, boolean termEach) {
    List<ContextEntry> entries = new ArrayList<>();
    entries.add(mapping("o", "http://example.org/o/"));
    Problem.Builder p = Problem.builder("big", "d");
    for (int i = 0; i < n; i++) {
      String name = "obj" + i;
      p.object(TypedName.of(name, null));
      if (termEach) {
        entries.add(mapping(name, "o:" + name));
      }
    }
    if (!termEach) {
      entries.add(mapping("@vocab", "http://example.org/o/"));
    }
    return resolver.resolve(p.context(new Context(entries, SourceSpan.NONE)).build(), null, ErrorHandler.silent());
  }

  private static TermMapping mapping(String term, String iri) {
    return new TermMapping(term, IriRef.bare(iri), SourceSpan.NONE);
  }
}
