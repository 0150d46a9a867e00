<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.evojoint</groupId>
    <artifactId>evojoint-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>

  <artifactId>evojoint-gui</artifactId>
  <name>evojoint gui</name>
  <description>The desktop application: ViewModels over the core (views to come).</description>

  <dependencies>
    <dependency>
      <groupId>org.evojoint</groupId>
      <artifactId>evojoint-core</artifactId>
    </dependency>
    <!-- properties and observable collections only: the ViewModels must stay testable without the toolkit -->
    <dependency>
      <groupId>org.openjfx</groupId>
      <artifactId>javafx-base</artifactId>
    </dependency>
    <!-- the layering rules (src-test/gui/.../architecture) -->
    <dependency>
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit-junit5</artifactId>
      <scope>test</scope>
    </dependency>
    <!-- ArchUnit logs through SLF4J; without a provider every test run starts with three lines of warnings -->
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-nop</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <testSourceDirectory>${evojoint.testRoot}/gui/java</testSourceDirectory>
  </build>
</project>
