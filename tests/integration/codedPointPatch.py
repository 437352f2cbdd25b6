"""A codedFixedValue point-patch condition built the way OpenFOAM's
dynamicCode builds it, for a user whom OpenFOAM refuses coded code.

OpenFOAM v1912 stops a codedFixedValue condition with "This code should not
be executed by someone with administrator rights" when the user is root
(dynamicCode::checkSecurity), as the test suite's machines run it.  This
script does by hand what codedFixedValuePointPatchField::prepare and
dynamicCode do for any other user: it takes the condition's entries (name,
code, codeInclude, localCode, codeOptions, codeLibs) from the field file,
fills OpenFOAM's own template (etc/codeTemplates/dynamicCode/
fixedValuePointPatchField*) with them and writes Make/files and Make/options
as dynamicCode does, into CASE/dynamicCode/NAME.  The caller runs
`wmake libso` there and loads the library (a condition of type NAME).

Usage: codedPointPatch.py FIELDFILE PATCH CASE  -> prints NAME
"""

import hashlib
import os
import re
import sys


def verbatim(entry, text):
    """The verbatim (#{ ... #}) entry of a dictionary text, or ''."""
    m = re.search(r'\b' + entry + r'\s*#\{(.*?)#\}', text, re.S)
    return m.group(1) if m else ''


def patch_entry(field_text, patch):
    """The text of a patch's dictionary in boundaryField (braces balanced;
    verbatim #{ #} blocks may hold braces of their own)."""
    m = re.search(r'\n\s*' + re.escape(patch) + r'\s*\{', field_text)
    assert m, 'no patch ' + patch
    i, depth = m.end(), 1
    while depth:
        if field_text.startswith('#{', i):
            i = field_text.index('#}', i) + 2
            continue
        c = field_text[i]
        depth += (c == '{') - (c == '}')
        i += 1
    return field_text[m.end():i - 1]


def main(field_file, patch, case):
    entry = patch_entry(open(field_file).read(), patch)
    name = re.search(r'\bname\s+(\w+)\s*;', entry).group(1)
    parts = {k: verbatim(k, entry) for k in
             ('code', 'codeInclude', 'localCode', 'codeOptions', 'codeLibs')}
    sha1 = hashlib.sha1(''.join(parts.values()).encode()).hexdigest()

    values = {
        'typeName': name,
        'FieldType': 'VectorField',
        'TemplateType': 'vector',
        'SHA1sum': sha1,
        'code': parts['code'],
        'codeInclude': parts['codeInclude'],
        'localCode': parts['localCode'],
    }

    def fill(text):
        text = text.replace('${verbose:-false}', 'false')
        return re.sub(r'\$\{(\w+)\}', lambda m: values[m.group(1)], text)

    templates = os.path.join(os.environ['WM_PROJECT_DIR'],
                             'etc/codeTemplates/dynamicCode')
    dst = os.path.join(case, 'dynamicCode', name)
    os.makedirs(os.path.join(dst, 'Make'), exist_ok=True)
    for ext in ('C', 'H'):
        base = 'fixedValuePointPatchFieldTemplate.' + ext
        text = open(os.path.join(templates, base)).read()
        open(os.path.join(dst, base), 'w').write(fill(text))

    # As codedFixedValuePointPatchField::prepare and dynamicCode write them
    open(os.path.join(dst, 'Make/files'), 'w').write(
        'fixedValuePointPatchFieldTemplate.C\n\n'
        'LIB = $(PWD)/../platforms/$(WM_OPTIONS)/lib/lib' + name + '\n')
    open(os.path.join(dst, 'Make/options'), 'w').write(
        'EXE_INC = -g \\\n-I$(LIB_SRC)/finiteVolume/lnInclude \\\n'
        + parts['codeOptions'].strip()
        + '\n\nLIB_LIBS = \\\n    -lOpenFOAM \\\n    -lfiniteVolume \\\n'
        + parts['codeLibs'].strip() + '\n')
    print(name)


if __name__ == '__main__':
    main(*sys.argv[1:4])
