package org.pddls.cli.build;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.lang.reflect.Method;
import org.junit.jupiter.api.Test;

/**
 * picocli's own Java 5 class files, rewritten, are Java 8 class files that the JVM verifies and runs: a
 * command line parsed and its usage printed by the rewritten classes alone, in a class loader of their own.
 */
class ClassFileUpgradeTest {

  @Test
  void picocliRewrittenParsesAndPrintsAsBefore() throws Exception {
    ClassLoader upgraded = new UpgradingLoader();
    Class<?> commandLine = Class.forName("picocli.CommandLine", true, upgraded);
    assertEquals(upgraded, commandLine.getClassLoader(), "the rewritten class, not the jar's");
    assertEquals(52, majorVersion("picocli/CommandLine$Help.class"));

    Class<?> spec = Class.forName("picocli.CommandLine$Model$CommandSpec", true, upgraded);
    Object command = spec.getMethod("create").invoke(null);
    Class<?> option = Class.forName("picocli.CommandLine$Model$OptionSpec", true, upgraded);
    Object builder = option.getMethod("builder", String.class, String[].class)
        .invoke(null, "--timeout", new String[0]);
    call(builder, "type", new Class<?>[] {Class.class}, int.class);
    call(builder, "description", new Class<?>[] {String[].class}, (Object) new String[] {"the deadline"});
    spec.getMethod("addOption", option).invoke(command, call(builder, "build", new Class<?>[0]));
    spec.getMethod("name", String.class).invoke(command, "demo");
    Object cli = commandLine.getConstructor(Object.class).newInstance(command);

    Object parsed = commandLine.getMethod("parseArgs", String[].class)
        .invoke(cli, (Object) new String[] {"--timeout", "7"});
    Method matched = parsed.getClass().getMethod("matchedOptionValue", String.class, Object.class);
    assertEquals(7, matched.invoke(parsed, "--timeout", 0));
    String usage = (String) commandLine.getMethod("getUsageMessage").invoke(cli);
    assertTrue(usage.contains("--timeout") && usage.contains("the deadline"), usage);
  }

  @Test
  void aRecentClassFileIsLeftAsItIs() throws IOException {
    try (InputStream in = ClassFileUpgradeTest.class.getResourceAsStream("ClassFileUpgradeTest.class")) {
      assertNull(ClassFileUpgrade.upgrade(in.readAllBytes()));
    }
  }

  /** A public method that may be declared by a class outside this package's reach (picocli's builders). */
  private static Object call(Object target, String name, Class<?>[] types, Object... args) throws Exception {
    Method m = target.getClass().getMethod(name, types);
    m.setAccessible(true);
    return m.invoke(target, args);
  }

  private static int majorVersion(String resource) throws IOException {
    try (InputStream in = ClassFileUpgradeTest.class.getClassLoader().getResourceAsStream(resource)) {
      byte[] upgraded = ClassFileUpgrade.upgrade(in.readAllBytes());
      assertNotNull(upgraded, resource + " is an old class file");
      return ((upgraded[6] & 0xff) << 8) | (upgraded[7] & 0xff);
    }
  }

  /** Defines every picocli class from its rewritten bytes; everything else comes from the parent. */
  private static final class UpgradingLoader extends ClassLoader {
    UpgradingLoader() {
      super(ClassFileUpgradeTest.class.getClassLoader());
    }

    @Override
    protected synchronized Class<?> loadClass(String name, boolean resolve) throws ClassNotFoundException {
      if (!name.startsWith("picocli.")) {
        return super.loadClass(name, resolve);
      }
      Class<?> c = findLoadedClass(name);
      if (c == null) {
        String resource = name.replace('.', '/') + ".class";
        try (InputStream in = getParent().getResourceAsStream(resource)) {
          if (in == null) {
            throw new ClassNotFoundException(name);
          }
          byte[] original = in.readAllBytes();
          byte[] upgraded = ClassFileUpgrade.upgrade(original);
          byte[] bytes = upgraded != null ? upgraded : original;
          c = defineClass(name, bytes, 0, bytes.length);
        } catch (IOException e) {
          throw new ClassNotFoundException(name, e);
        }
      }
      if (resolve) {
        resolveClass(c);
      }
      return c;
    }
  }
}
