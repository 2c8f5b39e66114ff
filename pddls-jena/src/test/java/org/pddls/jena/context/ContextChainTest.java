package org.pddls.jena.context;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.Domain;

/** A chain of local context files longer than the processor allows is said to be one, not a remote failure. */
class ContextChainTest {

  @Test
  void aLongLocalChainIsNamedForWhatItIs(@TempDir Path dir) throws Exception {
    int n = 300;
    for (int i = 0; i < n; i++) {
      String own = "{\"t" + i + "\": \"http://example.org/" + i + "\"}";
      String context = i + 1 < n ? "[\"c" + (i + 1) + ".jsonld\", " + own + "]" : own;
      Files.writeString(dir.resolve("c" + i + ".jsonld"), "{\"@context\": " + context + "}");
    }
    Domain d = Fixtures.demoDomain(Fixtures.contextIn(dir.resolve("d.pddls").toString(), "<", "c0.jsonld"));
    List<Diagnostic> seen = new ArrayList<>();
    AtomicReference<Throwable> thrown = new AtomicReference<>();
    // The processor recurses once per document: a stack of its own, as the command line's is.
    Thread t = new Thread(null, () -> {
      try {
        ContextResolver.create(ContextSettings.builder().allowFolder(dir).build()).resolve(d, seen::add);
      } catch (Throwable e) {
        thrown.set(e);
      }
    }, "resolve", 256L << 20);
    t.start();
    t.join();
    assertEquals(ContextException.class, thrown.get() == null ? null : thrown.get().getClass(), String.valueOf(thrown.get()));
    assertEquals("context-chain-too-long", seen.get(0).code(), seen::toString);
    assertFalse(seen.get(0).message().contains("remote"), seen::toString);
  }

  /** Thousands of chained documents: the same error on an ordinary stack, from the walk, not a stack overflow. */
  @Test
  void thousandsOfChainedDocumentsStopAtTheLimit(@TempDir Path dir) throws Exception {
    int n = 3000;
    for (int i = 0; i < n; i++) {
      String context = i + 1 < n ? "\"c" + (i + 1) + ".jsonld\"" : "{\"t\": \"http://example.org/t\"}";
      Files.writeString(dir.resolve("c" + i + ".jsonld"), "{\"@context\": " + context + "}");
    }
    Domain d = Fixtures.demoDomain(Fixtures.contextIn(dir.resolve("d.pddls").toString(), "<", "c0.jsonld"));
    List<Diagnostic> seen = new ArrayList<>();
    Thread t = new Thread(null, () -> {
      try {
        ContextResolver.create(ContextSettings.builder().allowFolder(dir).build()).resolve(d, seen::add);
      } catch (ContextException expected) {
        // the diagnostics say why
      }
    }, "resolve", 512L << 10);
    t.start();
    t.join();
    assertEquals("context-chain-too-long", seen.get(0).code(), seen::toString);
  }
}
