// aislebench: the command line tool (placeholder entry until the CLI lands).
int main() { return 0; }
