package org.pddls.cli;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.attribute.UserPrincipal;
import java.security.SecureRandom;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/**
 * The hidden temporary files and folders outputs are written into before they are moved into place. Their
 * names say whose they are, {@code .NAME.pddls-PID-RANDOM.tmp} (a folder: without {@code .tmp}), so that a
 * later run into the same folder can remove those of a process that no longer lives (killed with -9, or
 * the machine stopped), and nothing else: never another user's. Those of this process are removed when it is asked to stop
 * (SIGTERM, Ctrl-C: the JVM's shutdown hooks run). They are created without explicit permissions, so the
 * operating system applies the umask as it does for any file the user creates.
 */
final class TempFiles {

  /** {@code .NAME.pddls-PID-RANDOM} or {@code .NAME.pddls-PID-RANDOM.tmp}. */
  static final Pattern OURS = Pattern.compile("\\..*\\.pddls-(\\d{1,19})-[0-9a-z]{6,16}(\\.tmp)?");

  /** Long target names are cut so that the temporary name stays within the usual 255-byte limit. */
  private static final int MAX_NAME_PART = 100;

  private static final long PID = ProcessHandle.current().pid();
  private static final SecureRandom RANDOM = new SecureRandom();
  private static final Set<Path> LIVE = ConcurrentHashMap.newKeySet();

  static {
    Runtime.getRuntime().addShutdownHook(new Thread(TempFiles::deleteLive, "pddls-temp-cleanup"));
  }

  private TempFiles() {}

  /** A new empty file beside {@code target}, with the permissions a new file gets (umask applied). */
  static Path newFile(Path folder, String targetName) throws IOException {
    while (true) {
      Path candidate = folder.resolve(name(targetName) + ".tmp");
      try {
        LIVE.add(candidate);
        return Files.createFile(candidate);
      } catch (FileAlreadyExistsException e) {
        LIVE.remove(candidate);
      } catch (IOException | RuntimeException e) {
        LIVE.remove(candidate);
        throw e;
      }
    }
  }

  /** A new empty folder in {@code folder}, with the permissions a new folder gets (umask applied). */
  static Path newFolder(Path folder, String targetName) throws IOException {
    while (true) {
      Path candidate = folder.resolve(name(targetName));
      try {
        LIVE.add(candidate);
        return Files.createDirectory(candidate);
      } catch (FileAlreadyExistsException e) {
        LIVE.remove(candidate);
      } catch (IOException | RuntimeException e) {
        LIVE.remove(candidate);
        throw e;
      }
    }
  }

  /** Deletes a temporary file or folder of this process (what is left of it after the move). */
  static void release(Path temp) throws IOException {
    try {
      deleteTree(temp);
    } finally {
      LIVE.remove(temp);
    }
  }

  /**
   * Removes the temporary files and folders in {@code folder} left by processes that no longer run. A
   * process id in use again by another process keeps its files: only a provably dead writer's are removed.
   * Failures are ignored: cleaning is a courtesy, the output does not depend on it.
   */
  static void removeStale(Path folder) {
    if (!Files.isDirectory(folder)) {
      return;
    }
    try (DirectoryStream<Path> entries = Files.newDirectoryStream(folder, ".*.pddls-*")) {
      for (Path entry : entries) {
        Long pid = writerOf(entry.getFileName().toString());
        if (pid != null && pid != PID && ProcessHandle.of(pid).isEmpty() && ownedByThisUser(entry)) {
          try {
            deleteTree(entry);
          } catch (IOException | RuntimeException e) {
            // Someone else's to clean, or gone already.
          }
        }
      }
    } catch (IOException | RuntimeException e) {
      // An unreadable folder is reported by the write itself.
    }
  }

  /**
   * Whether the entry belongs to the user this process runs as: a temporary name of another user's (in a
   * shared folder such as /tmp) is not provably ours, even for root, who could delete it.
   */
  private static boolean ownedByThisUser(Path entry) throws IOException {
    UserPrincipal owner = Files.getOwner(entry, LinkOption.NOFOLLOW_LINKS);
    UserPrincipal self = entry.getFileSystem().getUserPrincipalLookupService()
        .lookupPrincipalByName(System.getProperty("user.name"));
    return owner.equals(self);
  }

  /** The process id in a temporary name of ours, or null when the name is not one. */
  static Long writerOf(String fileName) {
    Matcher m = OURS.matcher(fileName);
    if (!m.matches()) {
      return null;
    }
    try {
      return Long.parseLong(m.group(1));
    } catch (NumberFormatException e) {
      return null;
    }
  }

  private static String name(String targetName) {
    String base = targetName.length() > MAX_NAME_PART ? targetName.substring(0, MAX_NAME_PART) : targetName;
    String random = Long.toString(RANDOM.nextLong() & Long.MAX_VALUE, 36);
    random = random.length() < 6 ? "000000".substring(random.length()) + random : random;
    return "." + base + ".pddls-" + PID + "-" + random;
  }

  static void deleteLive() {
    for (Path p : List.copyOf(LIVE)) {
      try {
        deleteTree(p);
      } catch (IOException | RuntimeException e) {
        // Stopping: nothing more can be done; the next run into the folder removes it.
      }
    }
  }

  static void deleteTree(Path path) throws IOException {
    if (!Files.exists(path, LinkOption.NOFOLLOW_LINKS)) {
      return;
    }
    if (!Files.isDirectory(path, LinkOption.NOFOLLOW_LINKS)) {
      Files.deleteIfExists(path);
      return;
    }
    List<Path> paths = new ArrayList<>();
    try (Stream<Path> walk = Files.walk(path)) {
      walk.forEach(paths::add);
    }
    for (int i = paths.size() - 1; i >= 0; i--) {
      Files.deleteIfExists(paths.get(i));
    }
  }
}
