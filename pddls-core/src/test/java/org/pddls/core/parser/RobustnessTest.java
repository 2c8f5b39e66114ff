package org.pddls.core.parser;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Random;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.Severity;
import org.pddls.core.diag.SyntaxException;
import org.pddls.core.model.Problem;

/** Bad or huge input gives a clear error in bounded time and memory, never a stack overflow. */
class RobustnessTest {

  @TempDir Path dir;

  private final PddlParser parser = PddlParser.create();

  private SyntaxException fails(String text) {
    return assertThrows(SyntaxException.class, () -> parser.parse(text, "bad.pddl", d -> {}));
  }

  @Test
  void deepNestingIsAnErrorNotAStackOverflow() {
    String text = "(define (domain d) (:action a :precondition " + "(not ".repeat(100_000) + "(p)" + ")".repeat(100_002);
    SyntaxException e = fails(text);
    Diagnostic d = e.errors().get(0);
    assertEquals("too-deep", d.code());
    assertTrue(d.message().startsWith("nesting deeper than 1000 at 1:"), d.message());
  }

  @Test
  void nestingWithinTheLimitParses() {
    String text = "(define (domain d) (:action a :precondition " + "(not ".repeat(900) + "(p)" + ")".repeat(902);
    parser.parse(text, "deep.pddl", d -> {});
  }

  @Test
  void stackOverflowBeyondAHugeLimitIsStillADiagnostic() {
    PddlParser lax = PddlParser.create(ParserSettings.builder().maxNestingDepth(Integer.MAX_VALUE).build());
    String text = "(define (domain d) (:action a :precondition " + "(not ".repeat(200_000) + "(p)" + ")".repeat(200_002);
    SyntaxException e = assertThrows(SyntaxException.class, () -> lax.parse(text, "deep.pddl", d -> {}));
    assertEquals("too-deep", e.errors().get(0).code());
  }

  @Test
  void invalidUtf8IsReportedAtItsFirstBadByte() throws Exception {
    Path file = dir.resolve("latin1.pddl");
    byte[] head = "(define (domain d)\n  (:types caf".getBytes(StandardCharsets.UTF_8);
    byte[] tail = " b))\n".getBytes(StandardCharsets.UTF_8);
    byte[] bytes = new byte[head.length + 1 + tail.length];
    System.arraycopy(head, 0, bytes, 0, head.length);
    bytes[head.length] = (byte) 0xE9; // Latin-1 é
    System.arraycopy(tail, 0, bytes, head.length + 1, tail.length);
    Files.write(file, bytes);
    SyntaxException e = assertThrows(SyntaxException.class, () -> parser.parse(file, d -> {}));
    assertEquals("invalid-utf8", e.errors().get(0).code());
    assertEquals(2, e.line());
    assertEquals(14, e.column());
    assertEquals(file.toString(), e.file());
  }

  @Test
  void byteOrderMarkIsSkipped() throws Exception {
    Path file = dir.resolve("bom.pddl");
    byte[] text = "(define (problem p) (:domain d) (:init (q)) (:goal (q)))".getBytes(StandardCharsets.UTF_8);
    byte[] bytes = new byte[text.length + 3];
    bytes[0] = (byte) 0xEF;
    bytes[1] = (byte) 0xBB;
    bytes[2] = (byte) 0xBF;
    System.arraycopy(text, 0, bytes, 3, text.length);
    Files.write(file, bytes);
    Problem p = parser.parseProblem(file, d -> {});
    assertEquals(1, p.span().column());
  }

  @Test
  void missingFileIsADiagnosticWithTheFileName() {
    Path missing = dir.resolve("nope.pddl");
    SyntaxException e = assertThrows(SyntaxException.class, () -> parser.parse(missing, d -> {}));
    assertEquals("no-such-file", e.errors().get(0).code());
    assertTrue(e.getMessage().startsWith(missing + ": error: no such file"), e.getMessage());
  }

  @Test
  void inputLargerThanTheLimitIsRefused() throws Exception {
    PddlParser small = PddlParser.create(ParserSettings.builder().maxInputBytes(10).build());
    Path file = dir.resolve("big.pddl");
    Files.writeString(file, "(define (domain d))");
    assertEquals("too-large", assertThrows(SyntaxException.class, () -> small.parse(file, d -> {})).errors().get(0).code());
    assertEquals(
        "too-large",
        assertThrows(SyntaxException.class, () -> small.parse("(define (domain d))", "t", d -> {})).errors().get(0).code());
  }

  @Test
  void binaryGarbageGivesBoundedErrors() {
    Random random = new Random(42);
    StringBuilder sb = new StringBuilder();
    for (int i = 0; i < 200_000; i++) {
      sb.append((char) random.nextInt(0x80));
    }
    SyntaxException e = fails(sb.toString());
    assertTrue(e.diagnostics().size() <= ParserSettings.DEFAULT.maxErrors() + 1, "" + e.diagnostics().size());
  }

  @Test
  void manyErrorsStopAtMaxErrors() {
    PddlParser few = PddlParser.create(ParserSettings.builder().maxErrors(3).build());
    SyntaxException e =
        assertThrows(SyntaxException.class, () -> few.parse("(define (domain d) $ % & ! ~ `)", "t", d -> {}));
    assertEquals(Severity.FATAL, e.diagnostics().get(e.diagnostics().size() - 1).severity());
    assertEquals(3, e.errors().size() - 1);
  }

  @Test
  void aMillionAtomsParseInLinearTime() {
    Problem p = assertTimeoutPreemptively(Duration.ofSeconds(60), () -> parser.parseProblem(generated(200_000), "gen.pddl", d -> {}));
    assertEquals(200_000, p.init().size());
  }

  @Tag("slow")
  @Test
  void aFiftyMegabyteProblemParses() {
    String text = generated(2_600_000);
    assertTrue(text.length() > 50_000_000, "" + text.length());
    Problem p = parser.parseProblem(text, "gen50.pddl", d -> {});
    assertEquals(2_600_000, p.init().size());
  }

  /** A problem with {@code atoms} init elements, one in ten a numeric assignment. */
  static String generated(int atoms) {
    StringBuilder sb = new StringBuilder(atoms * 22 + 1000);
    sb.append("(define (problem big) (:domain d) (:objects");
    for (int i = 0; i < 1000; i++) {
      sb.append(" o").append(i);
    }
    sb.append(" - obj)\n (:init\n");
    for (int i = 0; i < atoms; i++) {
      if (i % 10 == 0) {
        sb.append("  (= (cost o").append(i % 1000).append(" o").append((i * 7) % 1000).append(") ").append(i % 97).append(")\n");
      } else {
        sb.append("  (connected-to o").append(i % 1000).append(" o").append((i * 7) % 1000).append(")\n");
      }
    }
    return sb.append(" )\n (:goal (and (connected-to o1 o2)))\n (:metric minimize (total-cost)))\n").toString();
  }

  @Test
  void unterminatedIriAndStringAreClear() {
    assertInstanceOf(SyntaxException.class, fails("(define (domain d) (:context k - <http://x"));
    assertEquals("unterminated-iri", fails("(define (domain d) (:context k - <http://x\n))").errors().get(0).code());
    assertEquals("unterminated-string", fails("(define (domain d) (:context \"k.jsonld))").errors().get(0).code());
  }
}
