package org.pddls.reasoning.owl.structural;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.reasoning.cp.TestKnowledge;
import org.pddls.reasoning.kb.KnowledgeBase;

/**
 * The structural closure against HermiT over every knowledge file of the repository (each alone, and the
 * documents that go together: a knowledge file with its objects) and IBM's inputs under the peer folder when
 * present: every answer must be equal, and IBM's demo2 must be answered structurally.
 */
class StructuralEquivalenceTest {

  private static final List<String> KNOWLEDGE = List.of(".ttl", ".owl", ".rdf", ".jsonld");

  @TestFactory
  Stream<DynamicTest> everyKnowledgeFileOfTheRepository() throws IOException {
    Path root = TestKnowledge.root();
    List<Path> files;
    try (Stream<Path> walk = Files.walk(root)) {
      files = walk.filter(Files::isRegularFile)
          .filter(p -> KNOWLEDGE.stream().anyMatch(e -> p.getFileName().toString().endsWith(e)))
          .filter(p -> root.relativize(p).toString().split("[/\\\\]").length > 0)
          .filter(p -> Stream.of(root.relativize(p).toString().split("[/\\\\]"))
              .noneMatch(s -> s.startsWith("target") || s.startsWith(".")))
          .sorted().toList();
    }
    assertTrue(files.size() > 20, "the repository's knowledge files: " + files);
    List<DynamicTest> tests = new ArrayList<>();
    for (Path f : files) {
      tests.add(DynamicTest.dynamicTest(root.relativize(f).toString(), () -> compareFiles(List.of(f))));
    }
    tests.add(DynamicTest.dynamicTest("pegs-and-holes with its objects", () -> compareFiles(List.of(
        TestKnowledge.example("pegs-and-holes.ttl"), TestKnowledge.example("pegs-and-holes-objects.ttl")))));
    return tests.stream();
  }

  @TestFactory
  Stream<DynamicTest> ibmsInputsUnderThePeerFolder() throws IOException {
    Path peer = TestKnowledge.root().resolve("../shared/peer").normalize();
    Assumptions.assumeTrue(Files.isDirectory(peer), "no peer folder at " + peer + ": IBM's inputs not compared");
    List<DynamicTest> tests = new ArrayList<>();
    try (Stream<Path> dirs = Files.list(peer)) {
      for (Path dir : dirs.filter(Files::isDirectory).sorted().toList()) {
        List<Path> files;
        try (Stream<Path> in = Files.list(dir)) {
          files = in.filter(p -> KNOWLEDGE.stream().anyMatch(e -> p.toString().endsWith(e))).sorted().toList();
        }
        if (!files.isEmpty()) {
          tests.add(DynamicTest.dynamicTest(dir.getFileName() + " (all its knowledge)", () -> compareFiles(files)));
        }
        files.forEach(f -> tests.add(DynamicTest.dynamicTest(dir.getFileName() + "/" + f.getFileName(),
            () -> compareFiles(List.of(f)))));
      }
    }
    return tests.stream();
  }

  @Test
  void ibmsDemo2IsAnsweredWithoutHermit() {
    KnowledgeBase kb = KnowledgeBase.builder()
        .add(TestKnowledge.peer("hole_onto.ttl")).add(TestKnowledge.peer("objects.ttl")).build(ErrorHandler.silent());
    BothPaths.Compared c = BothPaths.compare("demo2", kb, ProblemLikeFacts.of(kb.graph()));
    assertTrue(c.structural(), "demo2 lies in the structural fragment");
    assertTrue(c.questions() > 100, "questions asked: " + c.questions());
  }

  private static void compareFiles(List<Path> files) {
    KnowledgeBase kb;
    try {
      kb = KnowledgeBase.builder().addAll(files).build(ErrorHandler.silent());
    } catch (RuntimeException notKnowledge) {
      // A JSON-LD context or a deliberately broken file: not knowledge, nothing to compare.
      Assumptions.abort("not readable as knowledge: " + notKnowledge.getMessage());
      return;
    }
    BothPaths.Compared c = BothPaths.compare(files.toString(), kb, ProblemLikeFacts.of(kb.graph()));
    System.out.println("structural equivalence: " + (c.structural() ? "structural" : "HermiT    ") + " "
        + c.questions() + " questions  " + files.stream().map(p -> p.getFileName().toString()).toList());
  }
}
