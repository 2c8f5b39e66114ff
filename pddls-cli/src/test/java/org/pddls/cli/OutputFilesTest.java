package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The one output mechanism of every command (-o, --out): special files written into, never replaced;
 * folders in the way refused before anything changes; stale temporary files of dead writers removed; the
 * umask honoured; the root folder refused with exit 2.
 */
class OutputFilesTest {

  @TempDir Path dir;

  private static final String DOMAIN = Fixtures.path("stacking", "domain.pddls");

  @Test
  void aFifoIsWrittenIntoAndStaysAFifo() throws Exception {
    Path fifo = dir.resolve("out.fifo");
    Assumptions.assumeTrue(mkfifo(fifo), "mkfifo not available");
    CompletableFuture<String> reader = CompletableFuture.supplyAsync(() -> {
      try {
        return Files.readString(fifo);
      } catch (IOException e) {
        throw new java.io.UncheckedIOException(e);
      }
    });
    CliRun r = CliRun.run("convert", DOMAIN, "--to", "pddl", "-o", fifo.toString());
    assertEquals(0, r.exitCode(), r::toString);
    assertEquals(CliRun.run("convert", DOMAIN, "--to", "pddl").out(), reader.get(20, TimeUnit.SECONDS));
    assertFalse(Files.isRegularFile(fifo, LinkOption.NOFOLLOW_LINKS), "still a FIFO");
    assertTrue(Files.exists(fifo, LinkOption.NOFOLLOW_LINKS));
  }

  /**
   * No reader ever opens the FIFO: the command's deadline ends the wait, exit 2, and nothing replaced it. The
   * same plan is made once before, so that the deadline finds the command waiting for the FIFO, not still
   * loading its classes and planning, on a slow machine too.
   */
  @Test
  void aFifoNobodyReadsEndsAtTheDeadline() throws Exception {
    Path fifo = dir.resolve("plan.fifo");
    Assumptions.assumeTrue(mkfifo(fifo), "mkfifo not available");
    List<String> args = new ArrayList<>(List.of("plan"));
    args.addAll(Fixtures.example("stacking"));
    CliRun planned = CliRun.run(args.toArray(String[]::new));
    assertEquals(0, planned.exitCode(), planned::toString);
    args.addAll(List.of("--timeout", "5", "--out", fifo.toString()));
    CliRun r = CliRun.run(args.toArray(String[]::new));
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains("no process opened this FIFO for reading before the deadline (5 s)"), r::toString);
    assertTrue(r.err().contains("raise --timeout"), r::toString);
    assertTrue(r.err().contains("waiting for a process to read the FIFO"), r::toString);
    assertFalse(Files.isRegularFile(fifo, LinkOption.NOFOLLOW_LINKS), "still a FIFO");
  }

  /** An empty output path ({@code --out "$UNSET"}) is refused, never taken as the current folder. */
  @Test
  void anEmptyOutputPathIsBadInputForEveryOutput() {
    List<List<String>> commands = new ArrayList<>();
    commands.add(new ArrayList<>(List.of("convert", DOMAIN, "--to", "pddl", "-o", "")));
    List<String> resolve = new ArrayList<>(List.of("resolve", "--quiet", "--out", ""));
    resolve.addAll(Fixtures.example("stacking"));
    commands.add(resolve);
    List<String> plan = new ArrayList<>(List.of("plan", "--out", ""));
    plan.addAll(Fixtures.example("stacking"));
    commands.add(plan);
    for (List<String> args : commands) {
      CliRun r = CliRun.run(args.toArray(String[]::new));
      assertEquals(2, r.exitCode(), r::toString);
      assertTrue(r.err().contains("pddls: error: the output path is empty"), r::toString);
    }
  }

  @Test
  void theRootFolderIsBadInputForEveryOutput() {
    CliRun convert = CliRun.run("convert", DOMAIN, "--to", "pddl", "-o", "/");
    assertEquals(2, convert.exitCode(), convert::toString);
    assertTrue(convert.err().contains("/: error: is a folder, not a file"), convert::toString);
    List<String> args = new ArrayList<>(List.of("resolve", "--out", "/"));
    args.addAll(Fixtures.example("stacking"));
    CliRun resolve = CliRun.run(args.toArray(String[]::new));
    assertEquals(2, resolve.exitCode(), resolve::toString);
    assertTrue(resolve.err().contains("is the root folder"), resolve::toString);
    assertFalse(resolve.err().contains("Exception"), resolve::toString);
  }

  @Test
  void aFolderInTheWayOfResolveLeavesTheOldSet() throws IOException {
    Path out = Files.createDirectories(dir.resolve("out"));
    Files.writeString(out.resolve("domain.pddl"), "old domain");
    Files.writeString(out.resolve("resolution.jsonld"), "old resolution");
    Files.createDirectories(out.resolve("problem.pddl"));
    List<String> args = new ArrayList<>(List.of("resolve", "--out", out.toString()));
    args.addAll(Fixtures.example("stacking"));
    CliRun r = CliRun.run(args.toArray(String[]::new));
    assertEquals(2, r.exitCode(), r::toString);
    assertTrue(r.err().contains("problem.pddl: error: is a folder") && r.err().contains("[out-in-the-way]"),
        r::toString);
    assertEquals("old domain", Files.readString(out.resolve("domain.pddl")));
    assertEquals("old resolution", Files.readString(out.resolve("resolution.jsonld")));
    assertEquals(List.of("domain.pddl", "problem.pddl", "resolution.jsonld"), names(out), "no temporary left");
  }

  /** A link where an output file goes, to a folder or to a file: refused, the old set and the link kept. */
  @Test
  void aSymbolicLinkInTheWayOfResolveLeavesTheOldSet() throws IOException {
    Path elsewhere = Files.createDirectories(dir.resolve("elsewhere"));
    Path linkedFile = Files.writeString(elsewhere.resolve("kept.pddl"), "kept");
    for (Path target : List.of(elsewhere, linkedFile)) {
      Path out = Files.createDirectories(dir.resolve("out-" + target.getFileName()));
      Files.writeString(out.resolve("domain.pddl"), "old domain");
      Path link = Files.createSymbolicLink(out.resolve("problem.pddl"), target);
      List<String> args = new ArrayList<>(List.of("resolve", "--out", out.toString()));
      args.addAll(Fixtures.example("stacking"));
      CliRun r = CliRun.run(args.toArray(String[]::new));
      assertEquals(2, r.exitCode(), r::toString);
      assertTrue(r.err().contains("problem.pddl: error: is a symbolic link") && r.err().contains("[out-in-the-way]"),
          r::toString);
      assertEquals("old domain", Files.readString(out.resolve("domain.pddl")));
      assertTrue(Files.isSymbolicLink(link), "the link is kept");
    }
    assertEquals("kept", Files.readString(linkedFile));
  }

  @Test
  void anExistingFolderGetsTheNewSetAndKeepsOtherFiles() throws IOException {
    Path out = Files.createDirectories(dir.resolve("out"));
    Files.writeString(out.resolve("domain.pddl"), "old domain");
    Files.writeString(out.resolve("notes.txt"), "mine");
    List<String> args = new ArrayList<>(List.of("resolve", "--quiet", "--out", out.toString()));
    args.addAll(Fixtures.example("stacking"));
    CliRun r = CliRun.run(args.toArray(String[]::new));
    assertEquals(0, r.exitCode(), r::toString);
    assertTrue(Files.readString(out.resolve("domain.pddl")).startsWith("(define (domain"));
    assertEquals("mine", Files.readString(out.resolve("notes.txt")));
    assertEquals(List.of("domain.pddl", "notes.txt", "problem.pddl", "resolution.jsonld"), names(out));
  }

  @Test
  void staleTemporariesOfDeadWritersAreRemovedAndNothingElse() throws Exception {
    Process gone = new ProcessBuilder("true").start();
    gone.waitFor();
    long dead = gone.pid();
    long alive = ProcessHandle.current().parent().map(ProcessHandle::pid).orElse(1L);
    Path staleFile = Files.writeString(dir.resolve(".x.pddl.pddls-" + dead + "-abcdef12.tmp"), "half");
    Path staleFolder = Files.createDirectories(dir.resolve(".out.pddls-" + dead + "-abcdef12"));
    Files.writeString(staleFolder.resolve("domain.pddl"), "half");
    Path running = Files.writeString(dir.resolve(".x.pddl.pddls-" + alive + "-abcdef12.tmp"), "in progress");
    Path user = Files.writeString(dir.resolve(".x.pddl.12345.tmp"), "someone else's");
    CliRun r = CliRun.run("convert", DOMAIN, "--to", "pddl", "-o", dir.resolve("x.pddl").toString());
    assertEquals(0, r.exitCode(), r::toString);
    assertFalse(Files.exists(staleFile), "a dead writer's file is removed");
    assertFalse(Files.exists(staleFolder), "a dead writer's folder is removed");
    assertTrue(Files.exists(running), "a living process's file stays");
    assertTrue(Files.exists(user), "a name that is not ours stays");
  }

  /** A dead writer's folder is removed without following its links; another user's temporaries stay. */
  @Test
  void staleCleaningFollowsNoLinkAndLeavesOtherUsersFiles() throws Exception {
    Process gone = new ProcessBuilder("true").start();
    gone.waitFor();
    long dead = gone.pid();
    Path victim = Files.createDirectories(dir.resolve("victim"));
    Files.writeString(victim.resolve("keep"), "keep");
    Path staleFolder = Files.createDirectories(dir.resolve(".out.pddls-" + dead + "-abcdef12"));
    Files.createSymbolicLink(staleFolder.resolve("sub"), victim);
    Path staleLink = Files.createSymbolicLink(dir.resolve(".y.pddl.pddls-" + dead + "-abcdef12.tmp"), victim);
    Path others = Files.writeString(dir.resolve(".z.pddl.pddls-" + dead + "-abcdef12.tmp"), "theirs");
    boolean chowned = chownToNobody(others);
    CliRun r = CliRun.run("convert", DOMAIN, "--to", "pddl", "-o", dir.resolve("x.pddl").toString());
    assertEquals(0, r.exitCode(), r::toString);
    assertFalse(Files.exists(staleFolder, java.nio.file.LinkOption.NOFOLLOW_LINKS));
    assertFalse(Files.exists(staleLink, java.nio.file.LinkOption.NOFOLLOW_LINKS));
    assertEquals("keep", Files.readString(victim.resolve("keep")), "a link's target is never cleaned");
    assertEquals(chowned, Files.exists(others), "another user's temporary stays");
  }

  private static boolean chownToNobody(Path file) {
    try {
      Files.setOwner(file, file.getFileSystem().getUserPrincipalLookupService().lookupPrincipalByName("nobody"));
      return true;
    } catch (IOException | UnsupportedOperationException e) {
      return false;
    }
  }

  @Test
  void temporariesOfThisProcessAreRemovedWhenItStops() throws IOException {
    Path temp = TempFiles.newFile(dir, "x.pddl");
    Path folder = TempFiles.newFolder(dir, "out");
    Files.writeString(folder.resolve("domain.pddl"), "half");
    assertEquals(ProcessHandle.current().pid(), TempFiles.writerOf(temp.getFileName().toString()));
    TempFiles.deleteLive();
    assertFalse(Files.exists(temp));
    assertFalse(Files.exists(folder));
  }

  @Test
  void theUmaskIsHonoured() throws Exception {
    Assumptions.assumeTrue(Files.isExecutable(Path.of("/bin/sh")), "no /bin/sh");
    Path file = dir.resolve("private.pddl");
    Path folder = dir.resolve("private");
    String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
    String cp = System.getProperty("java.class.path");
    String convert = String.join(" ", quote(java), "-cp", quote(cp), "org.pddls.cli.PddlsCommand", "convert",
        quote(DOMAIN), "--to", "pddl", "-o", quote(file.toString()));
    List<String> resolveArgs = new ArrayList<>(List.of(quote(java), "-cp", quote(cp), "org.pddls.cli.PddlsCommand",
        "resolve", "--quiet", "--out", quote(folder.toString())));
    Fixtures.example("stacking").forEach(a -> resolveArgs.add(quote(a)));
    Process p = new ProcessBuilder("/bin/sh", "-c",
        "umask 077 && " + convert + " && " + String.join(" ", resolveArgs))
        .redirectErrorStream(true).start();
    String output = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
    assertEquals(0, p.waitFor(), output);
    assertEquals("rw-------", PosixFilePermissions.toString(Files.getPosixFilePermissions(file)), output);
    assertEquals("rwx------", PosixFilePermissions.toString(Files.getPosixFilePermissions(folder)));
    assertEquals("rw-------",
        PosixFilePermissions.toString(Files.getPosixFilePermissions(folder.resolve("problem.pddl"))));
  }

  private static String quote(String s) {
    return "'" + s.replace("'", "'\\''") + "'";
  }

  private static boolean mkfifo(Path fifo) {
    try {
      Process p = new ProcessBuilder("mkfifo", fifo.toString()).redirectErrorStream(true).start();
      return p.waitFor() == 0 && Files.exists(fifo);
    } catch (IOException e) {
      return false;
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      return false;
    }
  }

  private static List<String> names(Path folder) throws IOException {
    try (var s = Files.list(folder)) {
      return s.map(p -> p.getFileName().toString()).sorted().toList();
    }
  }
}
