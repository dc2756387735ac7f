/* fw_main.c — the cross-compiled consumer's entry (newlib's crt0 calls main); it only has to link. */
int consumer_run(void);
int main(void);

int main(void)
{
    return consumer_run();
}
