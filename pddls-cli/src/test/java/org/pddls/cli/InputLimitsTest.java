package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import picocli.CommandLine.TypeConversionException;

/** Every file a command reads is a regular file within --max-input-size; else exit 2 naming it. */
class InputLimitsTest {

  @TempDir Path dir;

  @Test
  void aDeviceIsRefusedWhereAFileIsMeant() {
    Assumptions.assumeTrue(Files.exists(Path.of("/dev/zero")), "no /dev/zero");
    CliRun check = CliRun.run("check", "/dev/zero");
    assertEquals(2, check.exitCode(), check::toString);
    assertTrue(check.err().startsWith("/dev/zero: error: is not a regular file"), check::toString);
    List<String> args = new ArrayList<>(List.of("resolve", "--kb", "/dev/zero"));
    args.addAll(Fixtures.example("stacking"));
    CliRun resolve = CliRun.run(args.toArray(String[]::new));
    assertEquals(2, resolve.exitCode(), resolve::toString);
    assertTrue(resolve.err().contains("/dev/zero: error: is not a regular file") && resolve.err().contains("[not-a-file]"),
        resolve::toString);
  }

  /**
   * An argument {@code @FILE} is not expanded by the command line (picocli would read {@code @/dev/zero} or a
   * FIFO without end): it is a name like any other, and repo query's {@code @FILE} goes through the checks.
   */
  @Test
  void anAtFileIsNeverReadByTheCommandLine() throws Exception {
    Assumptions.assumeTrue(Files.exists(Path.of("/dev/zero")), "no /dev/zero");
    Path fifo = dir.resolve("fifo");
    Process mk = new ProcessBuilder("mkfifo", fifo.toString()).start();
    Assumptions.assumeTrue(mk.waitFor() == 0, "no mkfifo");
    CliRun check = org.junit.jupiter.api.Assertions.assertTimeoutPreemptively(java.time.Duration.ofSeconds(120),
        () -> CliRun.run("check", "@" + fifo));
    assertEquals(2, check.exitCode(), check::toString);
    assertTrue(check.err().contains("@" + fifo), check::toString);
    for (String at : List.of("@/dev/zero", "@" + fifo)) {
      CliRun query = org.junit.jupiter.api.Assertions.assertTimeoutPreemptively(java.time.Duration.ofSeconds(120),
          () -> CliRun.run("repo", "query", "--repo", dir.resolve("repo").toString(), at));
      assertEquals(2, query.exitCode(), query::toString);
      assertTrue(query.err().contains("is not a regular file") && query.err().contains("[not-a-file]"), query::toString);
    }
  }

  @Test
  void everyKindOfInputIsBoundedBySize() throws IOException {
    String domain = Fixtures.path("stacking", "domain.pddls");
    String problem = Fixtures.path("stacking", "problem.pddls");
    Path plan = Files.writeString(dir.resolve("plan.txt"), "(pick a)\n".repeat(1000));
    CliRun check = CliRun.run("check", "--max-input-size", "64", domain);
    assertEquals(2, check.exitCode(), check::toString);
    assertTrue(check.err().contains(domain + ": error: is ") && check.err().contains("larger than --max-input-size (64 bytes)")
        && check.err().contains("[input-too-large]"), check::toString);
    CliRun validate = CliRun.run("validate", "--max-input-size", "4k", domain, problem, plan.toString());
    assertEquals(2, validate.exitCode(), validate::toString);
    assertTrue(validate.err().contains(plan + ": error: is 8.8 KB, larger than --max-input-size (4 KB)"),
        validate::toString);
    List<String> args = new ArrayList<>(List.of("resolve", "--max-input-size", "1k"));
    args.addAll(Fixtures.example("stacking"));
    CliRun resolve = CliRun.run(args.toArray(String[]::new));
    assertEquals(2, resolve.exitCode(), resolve::toString);
    assertTrue(resolve.err().contains("stacking.ttl: error: is "), resolve::toString);
  }

  @Test
  void aContextFileIsBoundedToo() throws IOException {
    Path context = Files.writeString(dir.resolve("big.jsonld"),
        "{\"@context\": {\"ex\": \"http://example.org/" + "x".repeat(4000) + "#\"}}");
    Path domain = Files.writeString(dir.resolve("d.pddls"),
        "(define (domain d) (:context \"big.jsonld\") (:predicates (p)))");
    CliRun r = CliRun.run("check", "--max-input-size", "2k", "--allow-folder", dir.toString(), domain.toString());
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains("size cap of 2048 bytes"), r::toString);
    assertEquals(0, CliRun.run("check", "--allow-folder", dir.toString(), domain.toString()).exitCode());
    assertTrue(Files.size(context) > 2048);
  }

  @ParameterizedTest(name = "{0}")
  @CsvSource({"1024, 1024", "512k, 524288", "64m, 67108864", "64MB, 67108864", "1g, 1073741824", "2GiB, 2147483648"})
  void sizesAcceptUnits(String text, long bytes) {
    assertEquals(bytes, ByteSize.parse(text));
  }

  @Test
  void badSizesAreUsageErrors() {
    assertThrows(TypeConversionException.class, () -> ByteSize.parse("0"));
    assertThrows(TypeConversionException.class, () -> ByteSize.parse("12q"));
    CliRun r = CliRun.run("check", "--max-input-size", "lots", Fixtures.path("stacking", "domain.pddls"));
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains("'lots' is not a size"), r::toString);
  }
}
