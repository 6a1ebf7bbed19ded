#!/usr/bin/env python3
"""Writes seed inputs for fuzz_portal_request (tests/fuzz/FuzzPortalRequest.cpp) into a folder.

An input is what one client sends on one connection. The seeds are every Device Portal call the
emulated headset answers (packages, known folders, listing, download, upload plain and chunked,
rename, delete), two requests on one connection, and refusals (no or wrong credentials, a
cross-site upload, a missing length, a name that is not UTF-8, a body that is not multipart), so
that the fuzzer starts from every branch of the request handling.
"""
import base64
import os
import sys

PACKAGE = "Plumb.Fuzz_1.0.0.0_x64__fuzz"  # as FuzzPortalRequest.cpp serves it
AUTH = "Authorization: Basic " + base64.b64encode(b"coordinator:s3cret").decode() + "\r\n"
APP = "knownfolderid=LocalAppData&packagefullname=" + PACKAGE


def request(method, target, headers="", body=b"", auth=True):
    head = f"{method} {target} HTTP/1.1\r\nHost: 127.0.0.1\r\n" + (AUTH if auth else "") + headers
    if body and "Transfer-Encoding" not in headers:
        head += f"Content-Length: {len(body)}\r\n"
    return head.encode() + b"\r\n" + body


def multipart(name, content, boundary="fuzzboundary"):
    return (f"--{boundary}\r\nContent-Disposition: form-data; name=\"file\"; filename=\"{name}\"\r\n"
            "Content-Type: application/octet-stream\r\n\r\n").encode() + content + \
        f"\r\n--{boundary}--\r\n".encode()


def chunked(body, piece=7):
    out = b""
    for i in range(0, len(body), piece):
        out += b"%x\r\n" % len(body[i:i + piece]) + body[i:i + piece] + b"\r\n"
    return out + b"0\r\n\r\n"


def seeds():
    form = "Content-Type: multipart/form-data; boundary=fuzzboundary\r\n"
    upload = f"/api/filesystem/apps/file?{APP}&path=%5CLocalState%5Cpacks&extract=false"
    files = f"/api/filesystem/apps/file?{APP}&path=%5CLocalState%5Cpacks"
    yield "packages", request("GET", "/api/app/packagemanager/packages")
    yield "knownfolders", request("GET", "/api/filesystem/apps/knownfolders")
    yield "list-root", request("GET", f"/api/filesystem/apps/files?{APP}&path=%5C")
    yield "list-packs", request("GET", f"/api/filesystem/apps/files?{APP}&path=%5CLocalState%5Cpacks")
    yield "download", request("GET", files + "&filename=site.plumbpack")
    yield "head", request("HEAD", files + "&filename=site.plumbpack")
    yield "upload", request("POST", upload, form, multipart("seed.bin", b"seed bytes"))
    yield "upload-two", request("POST", upload, form,
                                multipart("one.bin", b"1")[:-len("--fuzzboundary--\r\n")] +
                                multipart("two.bin", b"2"))
    yield "upload-chunked", request("POST", upload, form + "Transfer-Encoding: chunked\r\n",
                                    chunked(multipart("chunked.bin", b"chunked bytes")))
    yield "upload-expect", request("POST", upload, form + "Expect: 100-continue\r\n",
                                   multipart("expect.bin", b"x"))
    yield "rename", request("POST", f"/api/filesystem/apps/rename?{APP}&path=%5CLocalState%5Cpacks"
                            "&filename=seed.bin&newfilename=renamed.bin")
    yield "delete", request("DELETE", files + "&filename=renamed.bin")
    yield "keep-alive", request("GET", "/api/app/packagemanager/packages") + \
        request("GET", "/api/filesystem/apps/knownfolders")
    yield "no-auth", request("GET", "/api/app/packagemanager/packages", auth=False)
    yield "wrong-auth", request("GET", "/api/app/packagemanager/packages",
                                "Authorization: Basic Y29vcmRpbmF0b3I6d3Jvbmc=\r\n", auth=False)
    yield "cross-site", request("POST", upload, form + "Origin: http://evil.example\r\n",
                                multipart("evil.bin", b"x"))
    yield "no-length", request("POST", upload, form)
    yield "not-utf8", request("GET", f"/api/filesystem/apps/files?{APP}&path=%5CLocalState%5C%FF")
    yield "traversal", request("GET", files + "&filename=..%5C..%5Cstatus.json")
    yield "not-multipart", request("POST", upload, "Content-Type: application/json\r\n", b"{}")
    yield "app-owned", request("POST", f"/api/filesystem/apps/file?{APP}&path=%5CLocalState"
                               "&extract=false", form, multipart("status.json", b"{}"))
    yield "unknown", request("GET", "/api/unknown")


def main():
    folder = sys.argv[1]
    os.makedirs(folder, exist_ok=True)
    for name, data in seeds():
        with open(os.path.join(folder, "seed-" + name), "wb") as out:
            out.write(data)


if __name__ == "__main__":
    main()
