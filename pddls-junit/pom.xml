<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.pddls</groupId>
    <artifactId>pddls-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <!-- For users' test suites: "my skill library still parses, resolves and plans" as JUnit 5 assertions. -->
  <artifactId>pddls-junit</artifactId>
  <name>PDDLS JUnit 5 kit</name>
  <description>Scenarios and assertions (solvable, unsolvable, plan length, resolved and entailed facts) for JUnit 5, with resolvers kept per knowledge set.</description>

  <dependencies>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-resolver</artifactId>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-planner</artifactId>
    </dependency>
    <dependency>
      <!-- The kit is used in tests, so JUnit's API (and opentest4j's AssertionFailedError) is compile scope. -->
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter-api</artifactId>
    </dependency>
    <dependency>
      <groupId>org.opentest4j</groupId>
      <artifactId>opentest4j</artifactId>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-reasoning</artifactId>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-simple</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>
</project>
