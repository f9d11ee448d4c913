 .copy "a/fuzz"
 .copy "b/fuzz"
